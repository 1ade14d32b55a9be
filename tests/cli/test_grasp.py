"""Contract of `bioaware grasp analyze|optimal --json < request.json`."""
import copy
import json

from clitest import CliTestCase

Q = [0.1, 0.9, 1.2, 0.9, 0, 0.6, 0.6, 0.4, 0.6, 0.6, 0.4, 0, 0.6, 0.6, 0.4, 0, 0, 0.6, 0.6, 0.4]
S1 = [[1], [1], [1], [1], [0], [1], [1], [0.67], [1], [1], [0.67], [0], [1], [1], [0.67], [0], [0], [1], [1], [0.67]]
ANALYZE = {
    "hand": "models/hands/the_first_hand.yaml",
    "q_joints_rad": Q,
    "contacts": [{"finger": "thumb", "type": "hard_finger"}, {"finger": "index", "type": "hard_finger"},
                 {"finger": "medium", "type": "soft_finger"}],
    "contact_stiffness_N_per_m": 1000,
    "joint_stiffness_Nm_per_rad": 2,
    "synergy": {"kind": "soft", "S": S1},
    "input": [0.05],
}
OPTIMAL = {
    "hand": "models/hands/the_first_hand.yaml",
    "q_joints_rad": [0.1164, 1.0472, 1.5708, 1.2392, 0, 0, 0.9599, 0.63993] + [0] * 12,
    "contacts": [{"finger": "thumb"}, {"finger": "index"}],
    "friction_coefficient": 1.5,
    "object_weight_N": 1.0,
}


def matvec(m, v):
    return [sum(a * b for a, b in zip(row, v)) for row in m]


class GraspCli(CliTestCase):
    def analyze(self, req):
        return self.json_ok("grasp", "analyze", "--json", stdin=json.dumps(req))

    def test_analyze_soft_position(self):
        out = self.analyze(ANALYZE)
        for key in ("G", "J", "Kc", "Kq", "dq_rad", "df_N", "du", "dtau_Nm", "internal_forces_basis", "quality"):
            self.assertIn(key, out)
        self.assertEqual(len(out["G"]), 6)
        self.assertEqual(len(out["G"][0]), 10)  # 3 + 3 + 4 components
        self.assertEqual(len(out["J"]), 10)
        self.assertEqual(len(out["J"][0]), 20)
        self.assertEqual(len(out["dq_rad"]), 20)
        self.assertEqual(len(out["du"]), 6)
        # (2.2) with δw = 0: the contact force variation is internal.
        gdf = matvec(out["G"], out["df_N"])
        self.assertLess(max(abs(x) for x in gdf), 1e-8)
        # (2.5): δf = Kc (J δq − Gᵀ δu).
        Jdq = matvec(out["J"], out["dq_rad"])
        Gt = list(map(list, zip(*out["G"])))
        Gtdu = matvec(Gt, out["du"])
        df = [1000 * (a - b) for a, b in zip(Jdq, Gtdu)]
        for a, b in zip(df, out["df_N"]):
            self.assertAlmostEqual(a, b, places=8)
        q = out["quality"]
        for key in ("min_singular_value_G", "isotropy_G", "ferrari_canny_epsilon"):
            self.assertIn(key, q)
        self.assertTrue(q["force_closure"])

    def test_analyze_adaptive_and_force_control(self):
        req = copy.deepcopy(ANALYZE)
        req["synergy"] = {"kind": "adaptive", "R": [[r[0] for r in S1]]}
        req["input"] = [0.01]
        out = self.analyze(req)
        # Position-controlled adaptive synergy: R δq = δz (2.19).
        self.assertAlmostEqual(sum(r[0] * dq for r, dq in zip(S1, out["dq_rad"])), 0.01, places=10)
        req["control"] = "force"
        req["preload_N"] = [0, 0, 1, 0, 0, 1, 0, 0, 1, 0]
        out = self.analyze(req)
        self.assertEqual(len(out["dq_rad"]), 20)

    def test_analyze_bad_input_names_the_field(self):
        for field, value, mention in (
            ("q_joints_rad", [0.1] * 5, "q_joints_rad"),
            ("contact_stiffness_N_per_m", -3, "contact_stiffness_N_per_m"),
            ("synergy", {"kind": "rigid"}, "synergy.kind"),
            ("input", [1, 2], "input"),
            ("hand", "models/hands/no_such_hand.yaml", "hand"),
            ("control", "torque", "control"),
            ("preload_N", [1, 2], "preload_N"),
        ):
            req = copy.deepcopy(ANALYZE)
            req[field] = value
            self.bad_input("grasp", "analyze", "--json", stdin=json.dumps(req), mentions=(mention,))
        req = copy.deepcopy(ANALYZE)
        req["contacts"][1]["finger"] = "pinky"
        self.bad_input("grasp", "analyze", "--json", stdin=json.dumps(req), mentions=("contacts[1].finger", "pinky"))
        req = copy.deepcopy(ANALYZE)
        del req["synergy"]
        self.bad_input("grasp", "analyze", "--json", stdin=json.dumps(req), mentions=("synergy", "missing"))
        self.bad_input("grasp", "analyze", "--json", stdin="{not json", mentions=("invalid JSON",))
        # Force-controlled soft synergies without any contact stiffness reaction: refused with the reason.
        req = copy.deepcopy(ANALYZE)
        req["contacts"] = [{"finger": "thumb", "type": "frictionless", "normal": [0, 0, 1]}]
        req["control"] = "force"
        self.bad_input("grasp", "analyze", "--json", stdin=json.dumps(req), mentions=("synergy",))

    def test_optimal_ball(self):
        out = self.json_ok("grasp", "optimal", "--json", stdin=json.dumps(OPTIMAL))
        self.assertEqual(out["status"], "optimal")
        self.assertTrue(out["feasible"])
        self.assertEqual(len(out["q_rad"]), 20)
        self.assertEqual(len(out["f_N"]), 6)
        names = [r["name"] for r in out["residuals"]]
        self.assertIn("cone[0]", names)
        self.assertIn("balance[2]", names)
        for r in out["residuals"]:
            if r["kind"] == "equality":
                self.assertLess(abs(r["value"]), 1e-6)
            else:
                self.assertLess(r["value"], 1e-6)
        # The contact forces hold the 1 N weight: their z components sum to 1 N.
        f = out["f_N"]
        self.assertAlmostEqual(f[2] + f[5], 1.0, places=6)
        self.assertGreater(out["cost_Nm"], 0)

    def test_optimal_trivial_and_infeasible(self):
        req = copy.deepcopy(OPTIMAL)
        del req["object_weight_N"]
        out = self.json_ok("grasp", "optimal", "--json", stdin=json.dumps(req))
        self.assertIn("note", out)
        self.assertLess(out["cost_Nm"], 1e-6)
        req = copy.deepcopy(OPTIMAL)
        req["contacts"] = [{"finger": "thumb", "type": "frictionless"}, {"finger": "index", "type": "frictionless"}]
        out = self.json_ok("grasp", "optimal", "--json", stdin=json.dumps(req))
        self.assertEqual(out["status"], "infeasible")
        self.assertFalse(out["feasible"])
        self.assertIn("reason", out)

    def test_optimal_bad_input(self):
        for field, value in (("friction_coefficient", -1), ("object_weight_N", -2), ("min_normal_force_N", "x"),
                             ("external_wrench", [1, 2, 3])):
            req = copy.deepcopy(OPTIMAL)
            req[field] = value
            self.bad_input("grasp", "optimal", "--json", stdin=json.dumps(req), mentions=(field,))


if __name__ == "__main__":
    import unittest
    unittest.main()
