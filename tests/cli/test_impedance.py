"""Contract of `bioaware impedance observe`, `simulate` and `search-regime`, and of `reproduce impedance`."""
import csv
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
