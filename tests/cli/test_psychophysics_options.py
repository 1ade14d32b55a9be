"""Every numeric option of `bioaware psychophysics ...` at its extremes (0, -1, 2^31, 2^63,
1e999, nan): exit 0 or 2, never 1; a refusal is one line on stderr naming the option and
nothing on stdout; `--help` states the counts, orders and units."""
import os
from concurrent.futures import ThreadPoolExecutor

from clitest import CliTestCase, run

EXTREMES = ("0", "-1", str(2 ** 31), str(2 ** 63), "1e999", "nan")


class PsychophysicsOptionExtremes(CliTestCase):
    def setUp(self):
        d = self.tmpdir()
        self.dir = d
        self.levels = os.path.join(d, "levels.csv")
        with open(self.levels, "w") as f:
            f.write("stimulus,n_correct,n_total\n10,23,30\n18,24,30\n51,30,30\n53,30,30\n")

    def commands(self):
        """(option, command line) for every numeric option: a valid command with that option's
        value replaced by {} (the session file of simulate is one per option and value)."""
        bases = {
            "simulate": (["psychophysics", "simulate", "--out", os.path.join(self.dir, "{file}.csv")],
                         {"--subjects": "2", "--repetitions": "1", "--seed": "1", "--weber-fraction": "0.1",
                          "--stop-after": "3"}),
            "fit": (["psychophysics", "fit", "--data", self.levels],
                    {"--threshold-pc": "0.5", "--jnd-pc": "0.75", "--bootstrap": "19", "--seed": "1",
                     "--reference": "118"}),
            "ci": (["psychophysics", "ci"], {"--successes": "1", "--trials": "10", "--level": "0.95"}),
        }
        out = []
        for command, (head, options) in bases.items():
            for option in options:
                args = list(head)
                for o, v in options.items():
                    args += [o, "{}" if o == option else v]
                out.append((option, command, args + ["--json"]))
        return out

    def test_every_numeric_option_exits_0_or_2(self):
        jobs = []
        for option, command, template in self.commands():
            for value in EXTREMES:
                file = f"{option.strip('-')}-{value.replace('-', 'minus')}"
                args = [value if a == "{}" else a.replace("{file}", file) for a in template]
                jobs.append((option, value, args))
        with ThreadPoolExecutor(max_workers=2) as pool:
            results = list(pool.map(lambda j: (j, run(*j[2], timeout=120)), jobs))
        for (option, value, args), (rc, out, err) in results:
            with self.subTest(option=option, value=value):
                self.assertIn(rc, (0, 2), f"{' '.join(args)} -> {rc}: {err}")
                if rc == 2:
                    self.assertEqual(out.strip(), "", "a refusal prints nothing on stdout")
                    lines = [l for l in err.splitlines() if l.strip()]
                    self.assertEqual(len(lines), 1, f"one line, got: {err!r}")
                    self.assertIn(option, lines[0])
                    self.assertNotIn("internal error", err)

    def test_out_of_range_integers_are_refused_not_saturated(self):
        # CLI11 would read 99999999999999999999 as INT64_MAX (and exit 0).
        err = self.bad_input("psychophysics", "ci", "--successes", "1", "--trials", "99999999999999999999", "--json",
                             mentions=("--trials", "99999999999999999999", "64-bit"))
        self.assertEqual(len(err.strip().splitlines()), 1)
        self.assertTrue(err.startswith("error: --trials: "), err)
        # A 32-bit option says so, on one line, instead of "Could not convert: --subjects = ...".
        err = self.bad_input("psychophysics", "simulate", "--out", os.path.join(self.dir, "s.csv"),
                             "--subjects", "4294967297", "--json", mentions=("--subjects", "4294967297", "32-bit"))
        self.assertNotIn("Could not convert", err)
        self.assertEqual(len(err.strip().splitlines()), 1)
        self.bad_input("psychophysics", "simulate", "--out", os.path.join(self.dir, "s.csv"), "--seed", "-1",
                       "--json", mentions=("--seed", "must be >= 0"))
        self.bad_input("psychophysics", "ci", "--successes", "1", "--trials", "10", "--level", "1e999", "--json",
                       mentions=("--level", "1e999"))
        self.bad_input("psychophysics", "fit", "--data", self.levels, "--reference", "nan", "--json",
                       mentions=("--reference", "nan"))
        self.bad_input("psychophysics", "ci", "--successes", "1", "--trials", str(10 ** 15 + 1), "--json",
                       mentions=("--trials", "1000000000000000"))
        self.bad_input("psychophysics", "simulate", "--out", os.path.join(self.dir, "s.csv"), "--repetitions",
                       "2147483647", "--json", mentions=("--repetitions", "10000"))
        self.bad_input("psychophysics", "fit", "--data", self.levels, "--bootstrap", "100001", "--json",
                       mentions=("--bootstrap", "100001"))
        # The largest N works with every method.
        for method in ("wald", "wilson", "clopper-pearson", "jeffreys", "agresti-coull", "wilson-cc", "wald-cc"):
            obj = self.json_ok("psychophysics", "ci", "--successes", "7", "--trials", str(10 ** 15), "--method", method,
                               "--json")
            self.assertTrue(0.0 <= obj["lower"] <= 7e-15 <= obj["upper"] <= 1.0, (method, obj))

    def test_help_states_counts_orders_and_units(self):
        for sub, needles in (
                ("pairwise", ("SS1", "SS3", "0|1", "95%")),
                ("ranking", ("5 x 5", "rows", "columns", "softest")),
                ("fit", ("parameter_unit", "ln of the stimulus", "10^12", "0..100000", "(0, 1)", "unit of --data")),
                ("ci", ("0..N", "1..10^15", "(0, 1)", "[lower, upper]")),
                ("simulate", ("1..999", "S01", "<= 10000", "N/m", "0..2^64-1", ">= 0"))):
            rc, out, err = run("psychophysics", sub, "--help")
            self.assertEqual(rc, 0, err)
            for n in needles:
                self.assertIn(n, out, f"psychophysics {sub} --help lacks {n!r}")
        rc, out, _ = run("--help")
        self.assertIn("psychometric fits", out)
