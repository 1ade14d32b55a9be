"""Contract of `bioaware impedance observe`, `simulate` and `search-regime`, and of `reproduce impedance`."""
import csv
from concurrent.futures import ThreadPoolExecutor
import json
import math
import os

from clitest import SRC, CliTestCase, run

HEADER = ["t_s", "q_rad", "theta1_rad", "theta2_rad", "tau1_Nm", "tau2_Nm", "tau_spring_Nm", "tau_ext_Nm"]
EST = ["t_s", "stiffness_Nm_per_rad", "damping_Nms_per_rad", "inertia_kgm2"]


def untuned_vsa_log(path, duration=4.0):
    """A VSA none of the models describe: Sigma = k(th2) (d + 2 d^3), d = q - th1, with k moved by a
    prescribed th2, an external torque on the link, I = 0.02, N = 0.1; motor 1 prescribed, tau1
    from its equation with B1 = 0.01, D1 = 0.2. Returns (rows, truth stiffness per row)."""
    I, N, B1, D1 = 0.02, 0.1, 0.01, 0.2
    T, sub = 1e-3, 10
    h = T / sub
    w1, w2 = 2 * math.pi * 1.7, 2 * math.pi * 3.9

    def th1(t):
        return 0.2 * math.sin(w1 * t) + 0.1 * math.sin(w2 * t), \
            0.2 * w1 * math.cos(w1 * t) + 0.1 * w2 * math.cos(w2 * t), \
            -0.2 * w1 * w1 * math.sin(w1 * t) - 0.1 * w2 * w2 * math.sin(w2 * t)

    def th2(t):
        return 1.0 + 0.5 * math.sin(2 * math.pi * 0.3 * t)

    def k(a):
        return 20.0 * a

    def sigma(q, t):
        d = q - th1(t)[0]
        return k(th2(t)) * (d + 2 * d ** 3)

    def tau_ext(t):
        return 0.3 * math.sin(2 * math.pi * 0.9 * t)

    def acc(t, q, dq):
        return (tau_ext(t) - N * dq - sigma(q, t)) / I

    q = dq = 0.0
    rows, truth = [], []
    for i in range(int(round(duration / T)) + 1):
        t = i * T
        a, da, dda = th1(t)
        s = sigma(q, t)
        rows.append([t, q, a, th2(t), B1 * dda + D1 * da - s, 0.0, s, tau_ext(t)])
        truth.append(k(th2(t)) * (1 + 6 * (q - a) ** 2))
        for j in range(sub):
            tj = t + j * h
            k1q, k1v = dq, acc(tj, q, dq)
            k2q, k2v = dq + h / 2 * k1v, acc(tj + h / 2, q + h / 2 * k1q, dq + h / 2 * k1v)
            k3q, k3v = dq + h / 2 * k2v, acc(tj + h / 2, q + h / 2 * k2q, dq + h / 2 * k2v)
            k4q, k4v = dq + h * k3v, acc(tj + h, q + h * k3q, dq + h * k3v)
            q += h / 6 * (k1q + 2 * k2q + 2 * k3q + k4q)
            dq += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v)
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["note"] + HEADER[::-1])  # any order, extra column ignored
        for r in rows:
            w.writerow(["x"] + [repr(v) for v in r[::-1]])
    return rows, truth, I, N


def write_log(path, lines):
    with open(path, "w") as f:
        f.write(",".join(HEADER) + "\n")
        for line in lines:
            f.write(line + "\n")


class ImpedanceCli(CliTestCase):
    def test_help_lists_observe(self):
        rc, out, _ = run("impedance", "--help")
        self.assertEqual(rc, 0)
        self.assertIn("observe", out)
        rc, out, _ = run("impedance", "observe", "--help")
        self.assertEqual(rc, 0)
        for opt in ("--log", "--motor-inertia", "--motor-damping", "--observer", "--out", "--json"):
            self.assertIn(opt, out)

    def test_untuned_vsa_is_observed(self):
        d = self.tmpdir()
        log, est = os.path.join(d, "log.csv"), os.path.join(d, "est.csv")
        rows, truth, I, N = untuned_vsa_log(log)
        obj = self.json_ok("impedance", "observe", "--log", log, "--motor-inertia", 0.01, "--motor-damping", 0.2,
                           "--out", est, "--json")
        self.assertEqual(set(obj), {"samples", "final", "skipped_samples", "sample_time_s", "warnings"})
        self.assertEqual(obj["samples"], len(rows))
        self.assertEqual(set(obj["final"]), {"stiffness_Nm_per_rad", "damping_Nms_per_rad", "inertia_kgm2"})
        with open(est) as f:
            table = list(csv.reader(f))
        self.assertEqual(table[0], EST)
        # An empty cell is "no estimate yet" (the EKF's 1/I not yet positive): never the text "nan".
        self.assertFalse(any("nan" in x.lower() for r in table[1:] for x in r))
        est_rows = [[float(x) if x else math.nan for x in r] for r in table[1:]]
        self.assertAlmostEqual(est_rows[-1][1], obj["final"]["stiffness_Nm_per_rad"], places=6)
        # Mean relative stiffness error after 1 s, against the truth at the time each estimate describes.
        errs = [abs(r[1] - truth[int(round(r[0] / 1e-3))]) / truth[int(round(r[0] / 1e-3))]
                for r in est_rows if r[0] >= 1.0]
        print("untuned VSA stiffness MRE", sum(errs) / len(errs))
        self.assertLess(sum(errs) / len(errs), 0.05)
        k_true = truth[int(round(est_rows[-1][0] / 1e-3))]
        self.assertLess(abs(obj["final"]["inertia_kgm2"] - I) / I, 0.05)
        self.assertLess(abs(obj["final"]["damping_Nms_per_rad"] - N) / N, 0.10)
        # The sensor variant and the combined observer run on the same log and print the same shape.
        obj = self.json_ok("impedance", "observe", "--log", log, "--motor-inertia", 0.01, "--motor-damping", 0.2,
                           "--spring-torque", "sensor", "--out", est, "--json")
        self.assertLess(abs(obj["final"]["stiffness_Nm_per_rad"] - k_true) / k_true, 0.10)
        obj = self.json_ok("impedance", "observe", "--log", log, "--motor-inertia", 0.01, "--motor-damping", 0.2,
                           "--observer", "combined", "--out", est, "--json")
        self.assertEqual(set(obj), {"samples", "final", "skipped_samples", "sample_time_s", "warnings"})

    def test_simulated_awas_round_trip(self):
        d = self.tmpdir()
        log, est = os.path.join(d, "log.csv"), os.path.join(d, "est.csv")
        sim = self.json_ok("impedance", "simulate", "--model", "models/vsa/awas.yaml", "--duration", 3,
                           "--out", log, "--json")
        self.assertEqual(sim["samples"], 3001)
        obj = self.json_ok("impedance", "observe", "--log", log, "--motor-inertia", sim["motor_inertia_kgm2"],
                           "--motor-damping", sim["motor_damping_Nms_per_rad"], "--out", est, "--json")
        self.assertLess(abs(obj["final"]["inertia_kgm2"] - sim["inertia_kgm2"]) / sim["inertia_kgm2"], 0.05)

    def test_bad_logs_name_the_line(self):
        d = self.tmpdir()
        log, est = os.path.join(d, "log.csv"), os.path.join(d, "est.csv")
        args = ("impedance", "observe", "--log", log, "--motor-inertia", 0.1, "--motor-damping", 1, "--out", est, "--json")
        with open(log, "w") as f:
            f.write("t_s,q_rad,theta1_rad\n0,0,0\n0.001,0,0\n")
        self.bad_input(*args, mentions=("log.csv", "theta2_rad"))
        write_log(log, ["0,0,0,0,0,0,0,0", "0.002,0,0,0,0,0,0,0", "0.001,0,0,0,0,0,0,0"])
        self.bad_input(*args, mentions=("log.csv:4", "t_s"))
        write_log(log, ["0,0,0,0,0,0,0,0", "0.001,0,0,0,nan,0,0,0"])
        self.bad_input(*args, mentions=("log.csv:3", "tau1_Nm"))
        self.bad_input("impedance", "observe", "--log", os.path.join(d, "none.csv"), "--motor-inertia", 0.1,
                       "--motor-damping", 1, "--out", est, "--json", mentions=("none.csv",))
        write_log(log, ["0,0,0,0,0,0,0,0", "0.001,0,0,0,0,0,0,0"])
        self.bad_input(*args, mentions=("rows",))
        self.bad_input("impedance", "observe", "--log", log, "--motor-inertia", -1, "--motor-damping", 1,
                       "--out", est, "--json", mentions=("--motor-inertia",))
        rc, _, _ = run("impedance", "observe", "--log", log, "--motor-inertia", 0.1, "--motor-damping", 1,
                       "--observer", "magic", "--out", est)
        self.assertEqual(rc, 2)


class ReproduceImpedanceCli(CliTestCase):
    def test_quick_section_shape(self):
        out_dir = self.tmpdir()
        obj = self.json_ok("reproduce", "impedance", "--quick", "--out", out_dir, "--json", timeout=600)
        errors = {"stiffness_mre", "damping_mre", "inertia_mre"}
        for model in ("awas", "aa"):
            self.assertEqual(set(obj[model]), {"thesis", "hard", "combined"})
            self.assertEqual(set(obj[model]["thesis"]["baseline"]), errors)
            self.assertEqual(set(obj[model]["hard"]["baseline_noise_free"]), errors)
            # The thesis regime: the thesis's observer within a factor 2.5 of its figure, ours half.
            self.assertTrue(obj[model]["thesis"]["reproduced"], model)
            self.assertTrue(obj[model]["thesis"]["improved_half"], model)
            for regime in ("thesis", "hard"):
                for v in obj[model][regime]["improved"].values():
                    self.assertGreaterEqual(v, 0.0)
                    self.assertLess(v, 0.2)  # fractions, not percent
            # (3.28) amplifies the error at each step with alpha T |q' - th1'| > 2: the hard
            # regime crosses it on many steps, the thesis regime on (almost) none.
            hard, thesis = obj[model]["hard"]["stability"], obj[model]["thesis"]["stability"]
            self.assertGreater(hard["largest_index"], 2.0)
            self.assertGreater(hard["share_above_2"], 0.005, model)
            self.assertLess(thesis["share_above_2"], 0.001, model)
            self.assertGreater(obj[model]["hard"]["baseline"]["stiffness_mre"], 1e3)
        self.assertLess(obj["awas"]["thesis"]["stability"]["largest_index"], 2.0)
        rob = obj["robustness"]
        for config in ("baseline", "improved"):
            for model in ("awas", "aa"):
                for observer in ("combined", "decoupled"):
                    self.assertTrue(0.0 <= rob[config][model][observer] <= 1.0)
        ids = {f["id"] for f in obj["figures"]}
        for fig in ("fig3.5", "fig3.7"):
            for q in ("stiffness", "damping", "inertia"):
                for suffix in ("", ".baseline", ".hard", ".hard.baseline", ".hard.baseline_noise_free",
                               ".combined.baseline", ".combined"):
                    self.assertIn(f"{fig}.{q}{suffix}", ids)
        by_id = {f["id"]: f for f in obj["figures"]}
        self.assertEqual(by_id["fig3.5.stiffness.baseline"]["kind"], "reproduction")
        self.assertEqual(by_id["fig3.5.stiffness.baseline"]["regime"], "thesis")
        self.assertEqual(by_id["fig3.5.stiffness"]["kind"], "improvement")
        self.assertEqual(by_id["fig3.7.inertia.hard.baseline"]["regime"], "hard")
        self.assertIn("noise off", by_id["fig3.5.damping.hard.baseline_noise_free"]["description"])
        for name in ("fig3_5_awas_stiffness.png", "fig3_7_aa_stiffness.png", "fig3_5_awas_hard_damping.png"):
            self.assertTrue(os.path.exists(os.path.join(out_dir, name)), name)


class SearchRegimeCli(CliTestCase):
    COLUMNS = ["sample_time_s", "duration_s", "motion_scale", "stiffness_mean_scale", "stiffness_variation_scale",
               "frequency_scale", "encoder_bits", "torque_noise_fraction", "discrete_model", "angle_unit",
               "baseline_stiffness_mre", "baseline_damping_mre", "baseline_inertia_mre",
               "improved_stiffness_mre", "improved_damping_mre", "improved_inertia_mre",
               "baseline_combined_stiffness_mre", "baseline_combined_damping_mre", "baseline_combined_inertia_mre",
               "reproduced", "improved_half", "distance", "failure"]

    def test_quick_search_writes_every_cell(self):
        out = os.path.join(self.tmpdir(), "cells.csv")
        obj = self.json_ok("impedance", "search-regime", "--model", "awas", "--quick", "--out", out, "--json")
        self.assertEqual(obj["figure"], "fig3.5")
        self.assertEqual(obj["thesis"], {"stiffness_mre": 0.051, "damping_mre": 0.067, "inertia_mre": 0.098})
        with open(out, newline="") as f:
            rows = list(csv.DictReader(f))
        self.assertEqual(list(rows[0].keys()), self.COLUMNS)
        self.assertEqual(len(rows), obj["cells"])
        self.assertEqual(obj["cells"], 4)  # regime_search.quick of models/vsa/awas.yaml: 1 x 2 x 2
        self.assertEqual(sum(r["reproduced"] == "1" for r in rows), obj["reproduced"])
        # The closest cell is the one with the smallest distance.
        best = min(rows, key=lambda r: float(r["distance"]))
        self.assertAlmostEqual(obj["closest"]["distance"], float(best["distance"]), places=4)
        for r in rows:
            thesis = (0.051, 0.067, 0.098)
            base = [float(r[f"baseline_{q}_mre"]) for q in ("stiffness", "damping", "inertia")]
            ok = all(t / 2.5 <= b <= 2.5 * t for b, t in zip(base, thesis))
            self.assertEqual(r["reproduced"] == "1", ok, r)

    def test_bad_input(self):
        self.bad_input("impedance", "search-regime", "--model", "no_such_model", "--json", mentions=("--model",))
        self.bad_input("impedance", "search-regime", "--model", "awas", "--threads", "0", "--quick", "--json",
                       mentions=("--threads",))
        rc, _, _ = run("impedance", "search-regime", "--model", "awas", "--factor", "0.5", "--json")
        self.assertEqual(rc, 2)
        # A model file without a regime_search grid names what is missing.
        d = self.tmpdir()
        src = os.path.join(SRC, "models", "vsa", "awas.yaml")
        text = open(src).read().split("\nregime_search:")[0]
        path = os.path.join(d, "no_grid.yaml")
        with open(path, "w") as f:
            f.write(text)
        self.bad_input("impedance", "search-regime", "--model", path, "--json", mentions=("regime_search",))


EXTREMES = ("0", "-1", str(2 ** 31), str(2 ** 63), "1e999", "nan")


class ImpedanceConfigMeansWhatItSays(CliTestCase):
    """`observe --config`: a model's name takes its tuned observer; a file's keys stay unless an option is given."""

    def simulate(self, d):
        log, truth = os.path.join(d, "log.csv"), os.path.join(d, "truth.csv")
        self.json_ok("impedance", "simulate", "--model", "agonist_antagonist", "--out", log, "--truth", truth, "--json")
        return log, truth

    def test_a_model_name_and_its_improved_block_agree(self):
        d = self.tmpdir()
        log, truth = self.simulate(d)
        est = os.path.join(d, "est.csv")
        by_name = self.json_ok("impedance", "observe", "--log", log, "--config", "agonist_antagonist", "--truth", truth,
                               "--out", est, "--json")
        self.assertAlmostEqual(by_name["errors"]["stiffness_mre"], 0.0103, delta=0.002)
        self.assertEqual(by_name["warnings"], [])
        by_path = self.json_ok("impedance", "observe", "--log", log, "--config", "models/vsa/agonist_antagonist.yaml",
                               "--truth", truth, "--out", est, "--json")
        self.assertEqual(by_path, by_name)
        # The model's observers.improved block alone, as a file: its spring_torque (sensor) holds
        # although --motor-inertia and --motor-damping are given.
        src = open(os.path.join(SRC, "models", "vsa", "agonist_antagonist.yaml")).read()
        block = src.split("\n  improved:\n")[1].split("\n\n")[0]
        config = os.path.join(d, "improved.yaml")
        with open(config, "w") as f:
            f.write("\n".join(line[4:] for line in block.splitlines()) + "\n")
        from_file = self.json_ok("impedance", "observe", "--log", log, "--motor-inertia", 1e-4, "--motor-damping", 0.0127,
                                 "--config", config, "--truth", truth, "--out", est, "--json")
        self.assertAlmostEqual(from_file["errors"]["stiffness_mre"], by_name["errors"]["stiffness_mre"], places=12)
        # Given on the command line, the option overrides the file.
        overridden = self.json_ok("impedance", "observe", "--log", log, "--motor-inertia", 1e-4, "--motor-damping", 0.0127,
                                  "--spring-torque", "motor_equation", "--config", config, "--truth", truth, "--out", est,
                                  "--json")
        self.assertNotEqual(overridden["final"], from_file["final"])
        # The default tuning takes Sigma from the motor equation: B1 is needed.
        self.bad_input("impedance", "observe", "--log", log, "--out", est, "--json", mentions=("--motor-inertia",))

    def test_nonsense_estimates_are_flagged(self):
        d = self.tmpdir()
        log, truth = self.simulate(d)
        est = os.path.join(d, "est.csv")
        obj = self.json_ok("impedance", "observe", "--log", log, "--motor-inertia", 1e-4, "--motor-damping", 0.0127,
                           "--observer", "combined", "--truth", truth, "--out", est, "--json")
        final, warnings = obj["final"], obj["warnings"]
        truth_k = [float(r["stiffness_Nm_per_rad"]) for r in csv.DictReader(open(truth))]
        self.assertGreater(final["stiffness_Nm_per_rad"], 3 * max(truth_k))  # the combined observer diverged ...
        self.assertTrue(any("stiffness" in w for w in warnings), warnings)  # ... and says so
        if final["damping_Nms_per_rad"] is not None and final["damping_Nms_per_rad"] < 0:
            self.assertTrue(any("damping" in w and "negative" in w for w in warnings), warnings)
        if final["inertia_kgm2"] is not None and final["inertia_kgm2"] > 3 * 0.0179:
            self.assertTrue(any("inertia" in w for w in warnings), warnings)
        # Without a truth, the model named as config judges them.
        obj = self.json_ok("impedance", "observe", "--log", log, "--observer", "combined", "--config", "agonist_antagonist",
                           "--out", est, "--json")
        self.assertTrue(any("agonist_antagonist" in w for w in obj["warnings"]), obj["warnings"])


class ImpedanceNumericExtremes(CliTestCase):
    """Every numeric option at 0, -1, 2^31, 2^63, 1e999 and nan: a result or a refusal (0 or 2), never 1."""

    def check(self, args, option, judged=None):
        """`judged`: the file a refusal may name instead (estimates that cannot be right are the log's)."""
        # The runs are independent and mostly wait for the process to start: run them side by side.
        with ThreadPoolExecutor(2) as pool:
            results = list(pool.map(lambda v: (v, *run(*args, option, v, "--json")), EXTREMES))
        for value, rc, out, err in results:
            self.assertIn(rc, (0, 2), f"{option} {value}: exit {rc}; stderr: {err}")
            self.assertNotIn("internal error", err, f"{option} {value}")
            if rc == 2:
                self.assertEqual(out.strip(), "", f"{option} {value}")
                self.assertTrue(option in err or (judged and judged in err), f"{option} {value}: names nothing: {err}")
                self.assertLess(len(err), 400, f"{option} {value}: a bound printed in full? {err}")

    def test_every_numeric_option(self):
        d = self.tmpdir()
        log, est = os.path.join(d, "log.csv"), os.path.join(d, "est.csv")
        self.json_ok("impedance", "simulate", "--model", "awas", "--duration", 1, "--out", log, "--json")
        sim = ("impedance", "simulate", "--model", "awas", "--out", os.path.join(d, "s.csv"))
        self.check(sim, "--duration")
        self.check(sim + ("--duration", "0.5"), "--seed")
        obs = ("impedance", "observe", "--log", log, "--out", est)
        self.check(obs + ("--motor-damping", "1.5"), "--motor-inertia", judged=log)
        self.check(obs + ("--motor-inertia", "0.15"), "--motor-damping", judged=log)
        search = ("impedance", "search-regime", "--model", "awas", "--quick")
        self.check(search + ("--threads", "2"), "--factor")
        self.check(search, "--threads")

    def test_refusals_are_one_line_with_readable_bounds(self):
        rc, out, err = run("impedance", "simulate", "--model", "awas", "--duration", "1e999", "--out", "/tmp/never.csv")
        self.assertEqual(rc, 2, err)
        self.assertEqual(len(err.strip().splitlines()), 1, err)
        self.assertNotIn("0000000000", err)
        self.assertIn("--duration", err)
        d = self.tmpdir()
        self.bad_input("impedance", "observe", "--log", d, "--motor-inertia", 1, "--motor-damping", 1, "--out",
                       os.path.join(d, "e.csv"), mentions=("is a directory",))
        self.bad_input("impedance", "simulate", "--model", d, "--out", os.path.join(d, "x.csv"),
                       mentions=("--model", "is a directory"))

    def test_help_states_columns_and_units(self):
        rc, out, _ = run("impedance", "observe", "--help")
        self.assertEqual(rc, 0)
        for text in ("t_s,q_rad,theta1_rad,theta2_rad,tau1_Nm,tau2_Nm,tau_spring_Nm,tau_ext_Nm", "kg m^2", "N m s/rad",
                     "stiffness_Nm_per_rad", "8 columns"):
            self.assertIn(text, out)
        rc, out, _ = run("impedance", "simulate", "--help")
        self.assertIn("Duration, s", out)
        self.assertIn("integer >= 0", out)
