"""Contract of `bioaware impedance simulate --faults PLAN` (docs/faults.md): the sensors of
the simulated VSA behind a fault plan, the faulty log observed, bad plans refused by field."""
import csv
import os

from clitest import CliTestCase


def write(path, text):
    with open(path, "w") as f:
        f.write(text)


class FaultPlanCli(CliTestCase):
    def test_faulty_log_is_observed(self):
        d = self.tmpdir()
        plan, log, est = (os.path.join(d, n) for n in ("plan.yaml", "log.csv", "est.csv"))
        write(plan, "seed: 3\nfaults:\n"
                    "  - {kind: drop, start_s: 1.0, duration_s: 0.5, probability: 0.5}\n"
                    "  - {kind: spike, channel: q_rad, start_s: 1.6, duration_s: 0.2, magnitude: 0.1, probability: 0.02}\n"
                    "  - {kind: freeze, channel: q_rad, start_s: 2.0, duration_s: 0.1}\n")
        sim = self.json_ok("impedance", "simulate", "--model", "models/vsa/awas.yaml", "--duration", 6,
                           "--faults", plan, "--out", log, "--json")
        self.assertEqual(sim["samples"], 6001)
        self.assertEqual(set(sim["faults"]), {"plan", "delivered", "dropped"})
        self.assertEqual(sim["faults"]["delivered"] + sim["faults"]["dropped"], 6001)
        self.assertGreater(sim["faults"]["dropped"], 150)  # half of 500 samples, binomial
        self.assertLess(sim["faults"]["dropped"], 350)
        with open(log) as f:
            self.assertEqual(len(list(csv.reader(f))) - 1, sim["faults"]["delivered"])
        obj = self.json_ok("impedance", "observe", "--log", log, "--motor-inertia", sim["motor_inertia_kgm2"],
                           "--motor-damping", sim["motor_damping_Nms_per_rad"], "--out", est, "--json")
        self.assertLess(abs(obj["final"]["inertia_kgm2"] - sim["inertia_kgm2"]) / sim["inertia_kgm2"], 0.05)
        # Without the plan the same command prints no "faults" key (the option is additive).
        plain = self.json_ok("impedance", "simulate", "--model", "models/vsa/awas.yaml", "--duration", 1,
                             "--out", log, "--json")
        self.assertNotIn("faults", plain)

    def test_nan_in_the_log_is_a_gap_that_observe_skips(self):
        d = self.tmpdir()
        plan, log, est = (os.path.join(d, n) for n in ("plan.json", "log.csv", "est.csv"))
        write(plan, '{"faults": [{"kind": "nan", "channel": "tau1_Nm", "start_s": 0.5, "duration_s": 0.01}]}')
        sim = self.json_ok("impedance", "simulate", "--model", "models/vsa/awas.yaml", "--duration", 1,
                           "--faults", plan, "--out", log, "--json")
        with open(log) as f:
            rows = list(csv.reader(f))
        self.assertEqual(rows[501][rows[0].index("tau1_Nm")], "")  # NaN written as an empty cell (t = 0.5 s)
        obj = self.json_ok("impedance", "observe", "--log", log, "--motor-inertia", sim["motor_inertia_kgm2"],
                           "--motor-damping", sim["motor_damping_Nms_per_rad"], "--out", est, "--json")
        self.assertIn(obj["skipped_samples"], (10, 11))  # the window's samples, the state held over them
        # Text that is no number is still refused naming line and column.
        rows[501][rows[0].index("tau1_Nm")] = "n/a"
        with open(log, "w", newline="") as f:
            csv.writer(f).writerows(rows)
        self.bad_input("impedance", "observe", "--log", log, "--motor-inertia", 0.15, "--motor-damping", 1.5,
                       "--out", est, "--json", mentions=("log.csv:502", "tau1_Nm", "n/a"))

    def test_bad_plans_name_the_field(self):
        d = self.tmpdir()
        plan, log = os.path.join(d, "plan.yaml"), os.path.join(d, "log.csv")
        args = ("impedance", "simulate", "--model", "models/vsa/awas.yaml", "--duration", 1, "--faults", plan,
                "--out", log, "--json")
        write(plan, "faults: [{kind: melt, start_s: 0}]")
        self.bad_input(*args, mentions=("faults[0].kind", "melt"))
        write(plan, "faults: [{kind: nan, channel: force_N, start_s: 0}]")
        self.bad_input(*args, mentions=("faults[0].channel", "force_N", "q_rad"))
        write(plan, "faults: [{kind: drop, start: 1}]")
        self.bad_input(*args, mentions=("faults[0].start", "unknown key"))
        self.bad_input("impedance", "simulate", "--model", "models/vsa/awas.yaml", "--faults",
                       os.path.join(d, "none.yaml"), "--out", log, "--json", mentions=("none.yaml",))
