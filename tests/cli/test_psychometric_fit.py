"""Contract of `bioaware psychophysics fit` and `psychophysics ci`, and `pairwise|ranking --ci`:
exact JSON shapes, values recomputed here from psignifit's and R's formulas, bad input exits 2."""
import math
import os

from clitest import CliTestCase

FIT_KEYS = {"threshold", "width", "lapse", "guess", "deviance", "ci95", "gof_p", "jnd", "levels",
            # the units labelled: threshold and width in parameter_unit, the same as stimuli
            "parameter_unit", "threshold_stimulus", "threshold_stimulus_ci95", "jnd_stimulus", "jnd_stimulus_ci95"}
METHODS = ("wald", "wald-cc", "wilson", "wilson-cc", "agresti-coull", "clopper-pearson", "jeffreys")


def weibull(x, m, w, lam, gamma=0.5, pc=0.5, alpha=0.05):
    """psignifit 4's Weibull (getSigmoidHandle): gumbel on ln x."""
    c = math.log(-math.log(alpha)) - math.log(-math.log(1 - alpha))
    f = 1 - math.exp(-math.exp(c / w * (math.log(x) - m) + math.log(-math.log(1 - pc))))
    return gamma + (1 - lam - gamma) * f


def logistic(x, m, w, lam, gamma, pc=0.5, alpha=0.05):
    f = 1 / (1 + math.exp(-2 * math.log(1 / alpha - 1) / w * (x - m) + math.log(1 / pc - 1)))
    return gamma + (1 - lam - gamma) * f


def write(path, text):
    with open(path, "w") as f:
        f.write(text)
    return path


def binom_pmf(k, n, p):
    return math.comb(n, k) * p ** k * (1 - p) ** (n - k)


class PsychometricFitCli(CliTestCase):
    def levels_csv(self, rows, name="d.csv"):
        return write(os.path.join(self.tmpdir(), name),
                     "stimulus,n_correct,n_total\n" + "".join(f"{x!r},{k},{n}\n" for x, k, n in rows))

    def test_fit_shape_and_recovery_of_known_parameters(self):
        # Expected counts of a 2AFC Weibull (m = ln 20, w = 1.2, lambda = 0.03) at 100000 trials a level.
        m, w, lam = math.log(20.0), 1.2, 0.03
        xs = [20 * math.exp(1.2 * (-0.8 + 1.7 * i / 9)) for i in range(10)]
        rows = [(x, round(100000 * weibull(x, m, w, lam)), 100000) for x in xs]
        obj = self.json_ok("psychophysics", "fit", "--data", self.levels_csv(rows), "--sigmoid", "weibull",
                           "--experiment", "2afc", "--json")
        self.assertEqual(set(obj), FIT_KEYS)
        self.assertEqual(set(obj["ci95"]), {"threshold", "width", "lapse"})
        self.assertAlmostEqual(obj["threshold"], m, delta=2e-3)
        self.assertAlmostEqual(obj["width"], w, delta=5e-3)
        self.assertAlmostEqual(obj["lapse"], lam, delta=1e-3)
        self.assertEqual(obj["guess"], 0.5)
        for key in ("threshold", "width", "lapse"):
            lo, hi = obj["ci95"][key]
            self.assertLessEqual(lo, obj[key])
            self.assertGreaterEqual(hi, obj[key])
        # The deviance of the returned parameters, recomputed from psignifit's formula.
        dev = 0.0
        for x, k, n in rows:
            p = weibull(x, obj["threshold"], obj["width"], obj["lapse"])
            dev += 2 * (k * math.log(k / (n * p)) + (n - k) * math.log((n - k) / (n * (1 - p))))
        self.assertAlmostEqual(obj["deviance"], dev, delta=1e-6 * max(1.0, dev))
        # JND at 75 % correct: Psi(jnd) = 0.75.
        self.assertAlmostEqual(weibull(obj["jnd"], obj["threshold"], obj["width"], obj["lapse"]), 0.75, places=9)
        self.assertGreater(obj["gof_p"], 0.01)
        self.assertEqual([l["stimulus"] for l in obj["levels"]], sorted(xs))
        self.assertEqual([l["n_total"] for l in obj["levels"]], [100000] * 10)

    def test_yesno_logistic_and_reference(self):
        m, w, lam, gamma = 2.0, 3.0, 0.02, 0.1
        xs = [0.5 * i for i in range(9)]
        rows = [(x, round(50000 * logistic(x, m, w, lam, gamma)), 50000) for x in xs]
        obj = self.json_ok("psychophysics", "fit", "--data", self.levels_csv(rows), "--sigmoid", "logistic",
                           "--experiment", "yesno", "--bootstrap", "0", "--reference", "4", "--json")
        self.assertEqual(set(obj), FIT_KEYS | {"weber_fraction"})
        self.assertAlmostEqual(obj["threshold"], m, delta=5e-3)
        self.assertAlmostEqual(obj["guess"], gamma, delta=2e-3)
        lo, hi = obj["ci95"]["threshold"]  # profile likelihood: no bootstrap needed
        self.assertLess(lo, obj["threshold"])
        self.assertGreater(hi, obj["threshold"])
        self.assertIsNone(obj["gof_p"])
        boot = self.json_ok("psychophysics", "fit", "--data", self.levels_csv(rows), "--sigmoid", "logistic",
                            "--experiment", "yesno", "--bootstrap", "0", "--intervals", "bootstrap", "--json")
        self.assertEqual(boot["ci95"]["threshold"], [None, None])  # bootstrap intervals without samples
        self.assertAlmostEqual(obj["weber_fraction"], obj["jnd"] / 4, places=12)

    def test_trial_level_rows_are_pooled(self):
        pooled = [(1.0, 3, 4), (2.0, 5, 8), (4.0, 7, 8)]
        trials = []
        for x, k, n in pooled:
            trials += [(x, 1, 1)] * k + [(x, 0, 1)] * (n - k)
        trials.reverse()
        args = ("--sigmoid", "logn", "--experiment", "2afc", "--seed", "3", "--json")
        a = self.json_ok("psychophysics", "fit", "--data", self.levels_csv(pooled), *args)
        b = self.json_ok("psychophysics", "fit", "--data", self.levels_csv(trials, "t.csv"), *args)
        self.assertEqual(a, b)
        self.assertEqual([(l["stimulus"], l["n_correct"], l["n_total"]) for l in b["levels"]], pooled)

    def test_fit_bad_data_exits_2(self):
        d = self.tmpdir()
        head = "stimulus,n_correct,n_total\n"
        cases = [
            ("a.csv", head + "1,5,10\n2,11,10\n3,9,10\n", "weibull", ("a.csv:3", "n_correct")),
            ("b.csv", head + "1,5,10\n2,-1,10\n3,9,10\n", "norm", ("b.csv:3", "n_correct", "'-1'")),
            ("c.csv", head + "1,5,10\n2,4,-10\n3,9,10\n", "norm", ("c.csv:3", "n_total")),
            ("e.csv", head + "0,5,10\n2,6,10\n3,9,10\n", "weibull", ("e.csv:2", "stimulus", "'0'")),
            ("f.csv", head + "-1,5,10\n2,6,10\n3,9,10\n", "logn", ("f.csv:2", "stimulus", "'-1'")),
            ("g.csv", head + "1,5,10\n2,6,10\n", "norm", ("g.csv", "at least 3")),
            ("h.csv", head + "1,5,10\n1,6,10\n2,9,10\n", "norm", ("h.csv", "at least 3")),
        ]
        for name, text, sigmoid, mentions in cases:
            self.bad_input("psychophysics", "fit", "--data", write(os.path.join(d, name), text),
                           "--sigmoid", sigmoid, "--experiment", "2afc", "--json", mentions=mentions)
        good = write(os.path.join(d, "ok.csv"), head + "1,5,10\n2,6,10\n3,9,10\n")
        self.bad_input("psychophysics", "fit", "--data", good, "--sigmoid", "probit", "--json",
                       mentions=("--sigmoid", "'probit'"))
        self.bad_input("psychophysics", "fit", "--data", good, "--experiment", "nafc:1", "--json",
                       mentions=("--experiment", "'nafc:1'"))
        self.bad_input("psychophysics", "fit", "--data", good, "--threshold-pc", "1.5", "--json",
                       mentions=("--threshold-pc",))
        self.bad_input("psychophysics", "fit", "--data", good, "--intervals", "wald", "--json",
                       mentions=("--intervals", "'wald'"))
        self.bad_input("psychophysics", "fit", "--data", os.path.join(d, "none.csv"), "--json",
                       mentions=("none.csv",))


class BinomialCiCli(CliTestCase):
    def ci(self, k, n, level, method):
        obj = self.json_ok("psychophysics", "ci", "--successes", k, "--trials", n, "--level", level,
                           "--method", method, "--json")
        self.assertEqual(set(obj), {"lower", "upper"})
        return obj["lower"], obj["upper"]

    def test_published_values(self):
        lo, hi = self.ci(5, 10, 0.90, "wilson")
        self.assertEqual((round(lo, 7), round(hi, 7)), (0.2692718, 0.7307282))
        lo, hi = self.ci(5, 10, 0.95, "clopper-pearson")
        self.assertEqual((round(lo, 6), round(hi, 6)), (0.187086, 0.812914))
        lo, hi = self.ci(5, 10, 0.95, "jeffreys")
        self.assertEqual((round(lo, 7), round(hi, 7)), (0.2235287, 0.7764713))

    def test_closed_forms_and_exact_tails(self):
        z = 1.959963984540054
        for k, n in ((0, 12), (17, 30), (30, 30)):
            p = k / n
            lo, hi = self.ci(k, n, 0.95, "wilson")
            c, h = (p + z * z / (2 * n)) / (1 + z * z / n), z / (1 + z * z / n) * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
            self.assertAlmostEqual(lo, max(0.0, c - h), places=12)
            self.assertAlmostEqual(hi, min(1.0, c + h), places=12)
            lo, hi = self.ci(k, n, 0.95, "wald")
            self.assertAlmostEqual(lo, max(0.0, p - z * math.sqrt(p * (1 - p) / n)), places=12)
            lo, hi = self.ci(k, n, 0.95, "clopper-pearson")
            if k > 0:  # P(X >= k | lo) = 2.5 %
                self.assertAlmostEqual(sum(binom_pmf(j, n, lo) for j in range(k, n + 1)), 0.025, places=9)
            else:
                self.assertEqual(lo, 0.0)
            if k < n:  # P(X <= k | hi) = 2.5 %
                self.assertAlmostEqual(sum(binom_pmf(j, n, hi) for j in range(0, k + 1)), 0.025, places=9)
            else:
                self.assertEqual(hi, 1.0)
            lo, hi = self.ci(k, n, 0.95, "jeffreys")
            self.assertEqual(lo == 0.0, k == 0)
            self.assertEqual(hi == 1.0, k == n)
        for m in METHODS:  # every method answers inside [0, 1] around K/N (all K: the C++ tests)
            lo, hi = self.ci(9, 10, 0.99, m)
            self.assertTrue(0.0 <= lo <= 0.9 <= hi <= 1.0, (m, lo, hi))

    def test_bad_input_exits_2(self):
        self.bad_input("psychophysics", "ci", "--successes", 11, "--trials", 10, "--json", mentions=("--successes", "11"))
        self.bad_input("psychophysics", "ci", "--successes", 0, "--trials", 0, "--json", mentions=("--trials", "0"))
        self.bad_input("psychophysics", "ci", "--successes", -1, "--trials", 10, "--json", mentions=("--successes",))
        self.bad_input("psychophysics", "ci", "--successes", 1, "--trials", 10, "--level", 1.2, "--json",
                       mentions=("--level", "1.2"))
        self.bad_input("psychophysics", "ci", "--successes", 1, "--trials", 10, "--method", "exact", "--json",
                       mentions=("--method", "'exact'"))

    def test_pairwise_and_ranking_take_ci(self):
        d = self.tmpdir()
        rows = ["subject,repetition,comparison,correct"] + [f"S{i},1,SS4,{int(i < 7)}" for i in range(10)]
        p = write(os.path.join(d, "p.csv"), "\n".join(rows) + "\n")
        obj = self.json_ok("psychophysics", "pairwise", "--responses", p, "--json")
        self.assertEqual(obj["ci_method"], "wilson")
        c = obj["comparisons"]["SS4"]
        self.assertEqual(c["ci95"], c["wilson_95"][:0] + list(self.ci(7, 10, 0.95, "wilson")))
        for m in ("clopper-pearson", "wald-cc"):
            obj = self.json_ok("psychophysics", "pairwise", "--responses", p, "--ci", m, "--json")
            self.assertEqual(obj["comparisons"]["SS4"]["ci95"], list(self.ci(7, 10, 0.95, m)))
            z = 1.96  # (4.7) stays the thesis's
            self.assertAlmostEqual(obj["comparisons"]["SS4"]["wald_95"][0], 0.7 - z * math.sqrt(0.21 / 10), places=12)
        self.bad_input("psychophysics", "pairwise", "--responses", p, "--ci", "exact", "--json", mentions=("--ci",))
        rk = ["subject,repetition,specimen,ranked_as"] + [f"A,1,SS{i},SS{i}" for i in range(1, 6)]
        r = write(os.path.join(d, "r.csv"), "\n".join(rk) + "\n")
        obj = self.json_ok("psychophysics", "ranking", "--responses", r, "--ci", "jeffreys", "--json")
        self.assertEqual(obj["total_accuracy_ci95"], list(self.ci(5, 5, 0.95, "jeffreys")))
        self.assertEqual(obj["relative_accuracy_ci95"][0], list(self.ci(1, 1, 0.95, "jeffreys")))
        self.assertEqual(obj["total_accuracy_wald_95"], [1.0, 1.0])
