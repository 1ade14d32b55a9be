"""Every numeric option of the ftsense commands ends in exit 0 or 2 (never 1, never a hang) for
0, -1, 2^31, 2^63, 1e999 and nan; the rig refuses a dataset beyond its memory budget before
allocating it; `ftsense contact --help` states the surfaces, pad models and sign convention;
the contact request's new keys (pads, friction) and results (status, force split)."""
import json
import os

from clitest import CliTestCase, run

EXTREMES = ["0", "-1", "2147483648", "9223372036854775808", "1e999", "nan"]
CAL = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "ftsense", "data", "ati_nano17_FT8577.cal")


class FtsenseNumericOptions(CliTestCase):
    def check(self, *args, timeout=120):
        rc, out, err = run(*args, timeout=timeout)
        self.assertIn(rc, (0, 2), f"{' '.join(args)} exited {rc}: {err[-400:]}")
        if rc == 2:
            self.assertTrue(err.strip(), "a refusal says why")
            self.assertNotIn("internal error", err)
        return rc

    def test_rig_calibrate_evaluate(self):
        d = self.tmpdir()
        data = os.path.join(d, "d.csv")
        self.json_ok("ftsense", "rig", "--out", data, "--per-set", "8", "--json")
        gauges = os.path.join(d, "g.csv")
        with open(gauges, "w") as f:
            f.write("g1_V,g2_V,g3_V,g4_V,g5_V,g6_V\n" + "0.01,0.02,0.0,-0.01,0.0,0.03\n" * 4)
        for v in EXTREMES:
            for opt in ("--per-set", "--flange-face", "--load-fraction", "--seed"):
                self.check("ftsense", "rig", "--out", os.path.join(d, "r.csv"), opt, v, "--json")
            self.check("ftsense", "calibrate", "--method", "global", "--data", data, "--flange-face", v, "--json")
            self.check("ftsense", "evaluate", "--calibration", CAL, "--gauges", gauges, "--bias-samples", v, "--json")

    def test_stream(self):
        for v in EXTREMES:
            for opt in ("--samples", "--duration", "--rate", "--timeout", "--counts-per-force",
                        "--counts-per-torque", "--min-force", "--seed"):
                # Bounded by --samples 20 (unless that is the option under test) and --duration 2.
                extra = [] if opt in ("--samples", "--duration") else ["--samples", "20"]
                bound = [] if opt == "--duration" else ["--duration", "2"]
                self.check("ftsense", "stream", opt, v, *extra, *bound, "--json", timeout=60)

    def test_rig_refuses_beyond_its_memory_budget_before_allocating(self):
        d = self.tmpdir()
        err = self.bad_input("ftsense", "rig", "--out", os.path.join(d, "big.csv"), "--per-set", "2000000000",
                             "--json", mentions=("--per-set", "2000000000", "MB", "budget"))
        self.assertIn("12000000000 samples", err)  # 6 face sets
        self.assertFalse(os.path.exists(os.path.join(d, "big.csv")))


class FtsenseContactContract(CliTestCase):
    def test_help_lists_surfaces_pads_and_the_sign_convention(self):
        rc, out, err = run("ftsense", "contact", "--help")
        self.assertEqual(rc, 0)
        for word in ("ellipsoid", "sphere", "cylinder", "plane", "superquadric", "hooke", "quadratic", "power",
                     "m = c x f + q", "pressing", "friction_coefficient"):
            self.assertIn(word, out, word)

    def test_status_split_and_pads(self):
        sphere = {"type": "sphere", "radius_m": 0.02}
        c, f = [0.0, 0.0, 0.02], [0.5, 0.0, -2.0]
        m = [c[1] * f[2] - c[2] * f[1], c[2] * f[0] - c[0] * f[2], 0.001]
        obj = self.json_ok("ftsense", "contact", "--json", stdin=json.dumps(
            {"surface": sphere, "friction_coefficient": 0.2, "wrenches": [f + m, [0, 0, 1e-4, 0, 0, 0],
                                                                           [0, 0, -2.0, 0, 0.1, 0]]}))
        r = obj["results"]
        self.assertEqual([x["status"] for x in r], ["ok", "force_below_threshold", "axis_misses_surface"])
        self.assertAlmostEqual(r[0]["normal_force_N"], 2.0, places=12)
        self.assertAlmostEqual(r[0]["tangential_force_N"], 0.5, places=12)
        self.assertAlmostEqual(r[0]["friction_ratio"], 0.25, places=12)
        self.assertAlmostEqual(r[0]["torsion_Nm"], 0.001, places=12)
        self.assertFalse(r[0]["inside_friction_cone"])  # 0.25 > 0.2
        for x in r:
            self.assertIn("residual", x)
            self.assertIn("iterations", x)
            self.assertIn("reason", x)
        # The same press on a Hooke pad 3 mm thick, k = 2000 N/m: on the sphere of r - 2/2000.
        padded = dict(sphere, pad={"model": "hooke", "thickness_m": 0.003, "stiffness_N_per_m": 2000})
        c2 = [0.0, 0.0, 0.019]
        m2 = [c2[1] * f[2] - c2[2] * f[1], c2[2] * f[0] - c2[0] * f[2], 0.0]
        p = self.json_ok("ftsense", "contact", "--json", stdin=json.dumps({"surface": padded, "wrenches": [f + m2]}))
        p = p["results"][0]
        self.assertEqual(p["status"], "ok")
        self.assertAlmostEqual(p["indentation_m"], 0.001, places=14)
        for a, b in zip(p["point_m"], c2):
            self.assertAlmostEqual(a, b, places=13)
        self.bad_input("ftsense", "contact", "--json", stdin=json.dumps(
            {"surface": dict(sphere, pad={"model": "gel"}), "wrenches": []}), mentions=("surface.pad.model", "gel"))
        self.bad_input("ftsense", "contact", "--json", stdin=json.dumps(
            {"surface": sphere, "friction_coefficient": -1, "wrenches": []}), mentions=("friction_coefficient",))
