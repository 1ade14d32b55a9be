"""Contract of `bioaware grasp softhand --json`: the PISA/IIT SoftHand closure trials."""
from clitest import CliTestCase


def matvec(m, v):
    return [sum(a * b for a, b in zip(row, v)) for row in m]


class GraspSoftHandCli(CliTestCase):
    def test_both_objects(self):
        out = self.json_ok("grasp", "softhand", "--json")
        self.assertEqual(out["joints"], 19)
        self.assertEqual(len(out["R_m_per_rad"]), 19)
        self.assertEqual(len(out["Ka_Nm_per_rad"]), 19)
        self.assertEqual(out["thesis"], {"grip_force_N": [25, 28], "holding_torque_Nm": [3, 3.5]})
        for name in ("cylinder", "disk"):
            trial = out["objects"][name]
            # 100 % is reached, or the motor stalls at the driver's current limit short of it.
            if trial["motor_stalled"]:
                self.assertLess(trial["settled_closure_percent"], 100.0)
                self.assertAlmostEqual(trial["settled_tension_N"], out["stall_tension_N"], delta=0.01 * out["stall_tension_N"])
            else:
                self.assertAlmostEqual(trial["settled_closure_percent"], 100.0, delta=0.01)
            self.assertLessEqual(trial["settled_tension_N"], out["stall_tension_N"] + 1e-6)
            g = trial["grasp"]
            self.assertEqual(g["status"], "ok")
            # Contacts only push (a released one carries nothing).
            for c in g["contacts"]:
                self.assertGreaterEqual(c["normal_force_N"], -1e-9)
            self.assertGreater(g["holding_torque_friction_Nm"], 0)
            # (2.2): the contact forces balance each other on the free object.
            total = [sum(c["force_N"][k] for c in g["contacts"]) for k in range(3)]
            self.assertLess(max(abs(x) for x in total), 1e-8)
            # The palm contacts' normal forces are the squeeze.
            palm = sum(c["normal_force_N"] for c in g["contacts"] if c["finger"] == "palm")
            self.assertAlmostEqual(palm, g["squeeze_N"], places=9)
        # The cylinder rests on the palm; the disk is held by the digits alone.
        self.assertGreater(out["objects"]["cylinder"]["grasp"]["squeeze_N"], 0)
        self.assertEqual(out["objects"]["disk"]["grasp"]["squeeze_N"], 0)
        disk_fingers = {c["finger"] for c in out["objects"]["disk"]["grasp"]["contacts"]}
        self.assertEqual(disk_fingers, {"thumb", "index", "middle", "ring", "little"})

    def test_partial_closure_one_object(self):
        out = self.json_ok("grasp", "softhand", "--object", "cylinder", "--closure", "90", "--json")
        self.assertEqual(list(out["objects"]), ["cylinder"])
        full = self.json_ok("grasp", "softhand", "--object", "cylinder", "--json")
        self.assertLess(out["objects"]["cylinder"]["settled_tension_N"], full["objects"]["cylinder"]["settled_tension_N"])

    def test_bad_inputs(self):
        self.bad_input("grasp", "softhand", "--object", "sphere", "--json", mentions=("--object", "sphere"))
        self.bad_input("grasp", "softhand", "--closure", "120", "--json", mentions=("--closure", "120"))
        self.bad_input("grasp", "softhand", "--hand", "/nonexistent.yaml", "--json", mentions=("/nonexistent.yaml",))
