"""Contract of `bioaware ftsense evaluate --calibration FTxxxxx.cal --gauges G.csv`: the wrenches in
N and N m of gauge voltages through an ATI calibration file, against numpy's product of the file's
own UserAxis rows (ATI's transformed matrix); the bias; bad files and options exit 2."""
import csv
import os
import re

import numpy as np

from clitest import CliTestCase, SRC

CAL = os.path.join(SRC, "tests/ftsense/data/ati_nano17_FT8577.cal")


def user_axis_si(path):
    """ATI's UserAxis rows of the file, in N and N m per volt (the file is in N and N-mm)."""
    with open(path) as f:
        text = f.read()
    rows = {n: [float(x) for x in v.split()] for n, v in re.findall(r'<UserAxis Name="(\w+)" values="([^"]+)"', text)}
    m = np.array([rows[a] for a in ("Fx", "Fy", "Fz", "Tx", "Ty", "Tz")])
    m[3:] *= 1e-3
    return m


class AtiCalibrationCli(CliTestCase):
    def gauges(self, volts):
        path = os.path.join(self.tmpdir(), "g.csv")
        with open(path, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["t_s"] + [f"g{i}_V" for i in range(1, 7)])
            for k, v in enumerate(volts):
                w.writerow([k * 1e-3] + list(v))
        return path

    def test_wrenches_match_atis_own_matrix(self):
        rng = np.random.default_rng(4)
        volts = rng.uniform(-2, 2, size=(20, 6))
        out_csv = os.path.join(self.tmpdir(), "w.csv")
        out = self.json_ok("ftsense", "evaluate", "--calibration", CAL, "--gauges", self.gauges(volts),
                           "--out", out_csv, "--json")
        self.assertEqual(out["columns"], ["fx_N", "fy_N", "fz_N", "tx_Nm", "ty_Nm", "tz_Nm"])
        self.assertEqual(out["samples"], 20)
        cal = out["calibration"]
        self.assertEqual((cal["serial"], cal["body_style"], cal["file_units"]["torque"]), ("FT8577", "Nano17", "N-mm"))
        self.assertAlmostEqual(cal["tool_transform"]["dz_m"], 6.096e-3, places=12)
        self.assertAlmostEqual(cal["max_load"]["tz_Nm"], 0.25, places=12)
        expected = volts @ user_axis_si(CAL).T
        got = np.array(out["wrenches"])
        # ATI rounds UserAxis to 5 decimals: 1.5e-5 per gauge volt in the file's units.
        np.testing.assert_allclose(got[:, :3], expected[:, :3], atol=6 * 2 * 1.5e-5)
        np.testing.assert_allclose(got[:, 3:], expected[:, 3:], atol=6 * 2 * 1.5e-8)
        with open(out_csv) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual(len(rows), 20)
        self.assertAlmostEqual(float(rows[3]["fz_N"]), got[3, 2], places=9)

    def test_bias_of_the_first_samples_is_subtracted(self):
        unloaded = np.full((4, 6), 0.25)
        loaded = unloaded[0] + np.array([[0.1, -0.2, 0.3, 0.0, 0.05, -0.1]])
        out = self.json_ok("ftsense", "evaluate", "--calibration", CAL, "--gauges",
                           self.gauges(np.vstack([unloaded, loaded])), "--bias-samples", "4", "--json")
        np.testing.assert_allclose(out["bias_V"], [0.25] * 6)
        np.testing.assert_allclose(out["wrenches"][0], [0.0] * 6, atol=1e-12)
        expected = (loaded - unloaded[0]) @ user_axis_si(CAL).T
        np.testing.assert_allclose(out["wrenches"][4][:3], expected[0][:3], atol=2e-4)

    def test_bad_files_and_options(self):
        g = self.gauges(np.zeros((2, 6)))
        self.bad_input("ftsense", "evaluate", "--calibration", CAL, mentions=("--gauges",))
        self.bad_input("ftsense", "evaluate", "--calibration", CAL, "--gauges", g, "--data", g, mentions=("--data",))
        self.bad_input("ftsense", "evaluate", "--calibration", CAL, "--gauges", g, "--bias-samples", "3",
                       mentions=("--bias-samples", "3"))
        short = os.path.join(self.tmpdir(), "short.csv")
        with open(short, "w") as f:
            f.write("g1_V,g2_V,g3_V,g4_V,g5_V\n1,2,3,4,5\n")
        self.bad_input("ftsense", "evaluate", "--calibration", CAL, "--gauges", short, mentions=("g6_V",))
        bad = os.path.join(self.tmpdir(), "FT1.cal")
        with open(CAL) as src, open(bad, "w") as f:
            f.write(src.read().replace('ForceUnits="N"', 'ForceUnits="stone"'))
        self.bad_input("ftsense", "evaluate", "--calibration", bad, "--gauges", g, mentions=("ForceUnits", "stone"))
        broken = os.path.join(self.tmpdir(), "FT2.cal")
        with open(broken, "w") as f:
            f.write("<FTSensor><Calibration")
        self.bad_input("ftsense", "evaluate", "--calibration", broken, "--gauges", g, mentions=("FT2.cal",))
        yaml_cal = os.path.join(self.tmpdir(), "c.yaml")
        with open(yaml_cal, "w") as f:
            f.write("method: global\n")
        self.bad_input("ftsense", "evaluate", "--calibration", yaml_cal, "--gauges", g, mentions=("--gauges",))
