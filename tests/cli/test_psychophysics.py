"""Contract of `bioaware psychophysics pairwise|ranking|simulate` and `reproduce psychophysics`."""
import json
import math
import os

from clitest import CliTestCase, run

Z = 1.96  # (4.7)'s Wald, as the thesis
Z_WILSON = 1.959963984540054  # Wilson's z everywhere: the exact quantile


def write(path, text):
    with open(path, "w") as f:
        f.write(text)
    return path


class PsychophysicsCli(CliTestCase):
    def test_pairwise_means_and_intervals(self):
        d = self.tmpdir()
        rows = ["subject,repetition,comparison,correct"]
        # SS1: 30 of 30 correct; SS4: 18 of 30.
        for s in range(10):
            for r in range(1, 4):
                rows.append(f"S{s},{r},SS1,1")
                rows.append(f"S{s},{r},SS4,{1 if s * 3 + r <= 18 else 0}")
        obj = self.json_ok("psychophysics", "pairwise", "--responses",
                           write(os.path.join(d, "p.csv"), "\n".join(rows) + "\n"), "--json")
        c = obj["comparisons"]
        self.assertEqual(sorted(c), ["SS1", "SS4"])
        self.assertEqual(c["SS1"]["n"], 30)
        self.assertEqual(c["SS1"]["mean_correct"], 1.0)
        self.assertEqual(c["SS1"]["wald_95"], [1.0, 1.0])
        self.assertAlmostEqual(c["SS1"]["wilson_95"][0], 30 / (30 + Z_WILSON * Z_WILSON), places=12)
        self.assertEqual(c["SS1"]["wilson_95"][1], 1.0)
        m = 0.6
        half = Z * math.sqrt(m * (1 - m) / 30)
        self.assertAlmostEqual(c["SS4"]["mean_correct"], m, places=12)
        self.assertAlmostEqual(c["SS4"]["wald_95"][0], m - half, places=12)
        self.assertAlmostEqual(c["SS4"]["wald_95"][1], m + half, places=12)
        lo, hi = c["SS4"]["wilson_95"]
        for p in (lo, hi):  # the score equation at both bounds
            self.assertAlmostEqual((m - p) ** 2, Z_WILSON * Z_WILSON * p * (1 - p) / 30, places=12)

    def test_one_wilson_z(self):
        # wilson_95 and ci95 (Wilson) are one interval, to the last bit, and the one
        # `psychophysics ci --method wilson` gives: the exact quantile, not 1.96.
        d = self.tmpdir()
        rows = ["subject,repetition,comparison,correct"] + [f"S{i},1,SS4,{int(i < 23)}" for i in range(30)]
        obj = self.json_ok("psychophysics", "pairwise", "--responses",
                           write(os.path.join(d, "p.csv"), "\n".join(rows) + "\n"), "--json")
        c = obj["comparisons"]["SS4"]
        self.assertEqual(c["wilson_95"], c["ci95"])
        ci = self.json_ok("psychophysics", "ci", "--successes", 23, "--trials", 30, "--json")
        self.assertEqual(c["wilson_95"], [ci["lower"], ci["upper"]])
        m = 23 / 30
        for p in c["wilson_95"]:
            self.assertAlmostEqual((m - p) ** 2, Z_WILSON * Z_WILSON * p * (1 - p) / 30, places=15)
        self.assertGreater(abs(c["wilson_95"][0] - (m + Z * Z / 60 - Z * math.sqrt(m * (1 - m) / 30 + Z * Z / 3600))
                               / (1 + Z * Z / 30)), 1e-7)  # not the 1.96 one
        # (4.7)'s Wald keeps the thesis's 1.96.
        self.assertAlmostEqual(c["wald_95"][0], m - Z * math.sqrt(m * (1 - m) / 30), places=14)
        rk = ["subject,repetition,specimen,ranked_as"] + [f"A,1,SS{i},SS{i}" for i in range(1, 6)]
        obj = self.json_ok("psychophysics", "ranking", "--responses", write(os.path.join(d, "r.csv"), "\n".join(rk) + "\n"),
                           "--json")
        ci = self.json_ok("psychophysics", "ci", "--successes", 5, "--trials", 5, "--json")
        self.assertEqual(obj["total_accuracy_ci95"], [ci["lower"], ci["upper"]])

    def test_ranking_confusion_and_accuracy(self):
        d = self.tmpdir()
        rows = ["subject,repetition,specimen,ranked_as"]
        perfect = ["SS1", "SS2", "SS3", "SS4", "SS5"]
        swapped = ["SS2", "SS1", "SS3", "SS4", "SS5"]
        for rep, ranks in ((1, perfect), (2, swapped)):
            for i, r in enumerate(ranks):
                rows.append(f"A,{rep},SS{i + 1},{r}")
        obj = self.json_ok("psychophysics", "ranking", "--responses",
                           write(os.path.join(d, "r.csv"), "\n".join(rows) + "\n"), "--json")
        self.assertEqual(obj["confusion"], [[1, 1, 0, 0, 0], [1, 1, 0, 0, 0], [0, 0, 2, 0, 0],
                                            [0, 0, 0, 2, 0], [0, 0, 0, 0, 2]])
        self.assertEqual(obj["relative_accuracy"], [0.5, 0.5, 1.0, 1.0, 1.0])
        self.assertAlmostEqual(obj["total_accuracy"], 0.8, places=12)

    def test_thesis_tables_through_the_cli(self):
        # The reconstructed trials of tables 4.2-4.4, written by the report, analysed by the CLI.
        out = self.tmpdir()
        self.json_ok("reproduce", "psychophysics", "--quick", "--out", out, "--json")
        for cond, trace in (("casr", 92), ("fyd", 123), ("fyd_vr", 126)):
            obj = self.json_ok("psychophysics", "ranking", "--responses",
                               os.path.join(out, f"psychophysics_{cond}_ranking.csv"), "--json")
            self.assertAlmostEqual(obj["total_accuracy"], trace / 150, places=12)
            self.assertEqual(sum(map(sum, obj["confusion"])), 150)

    def test_bad_files(self):
        d = self.tmpdir()
        p = write(os.path.join(d, "p.csv"), "subject,repetition,comparison,correct\nA,1,SS1,1\nA,1,SS2,yes\n")
        self.bad_input("psychophysics", "pairwise", "--responses", p, "--json",
                       mentions=("p.csv:3", "correct", "'yes'"))
        p = write(os.path.join(d, "q.csv"), "subject,repetition,correct\nA,1,1\n")
        self.bad_input("psychophysics", "pairwise", "--responses", p, "--json", mentions=("comparison",))
        p = write(os.path.join(d, "r.csv"),
                  "subject,repetition,specimen,ranked_as\nA,1,SS1,SS1\nA,1,SS1,SS2\n")
        self.bad_input("psychophysics", "ranking", "--responses", p, "--json",
                       mentions=("r.csv:3", "specimen", "SS1 appears twice"))
        p = write(os.path.join(d, "s.csv"), "subject,repetition,specimen,ranked_as\nA,1,SS7,SS1\n")
        self.bad_input("psychophysics", "ranking", "--responses", p, "--json",
                       mentions=("s.csv:2", "specimen", "'SS7'"))
        self.bad_input("psychophysics", "ranking", "--responses", os.path.join(d, "none.csv"), "--json",
                       mentions=("none.csv",))

    def test_simulated_session_resumes(self):
        d = self.tmpdir()
        whole, parts = os.path.join(d, "whole.csv"), os.path.join(d, "parts.csv")
        args = ("psychophysics", "simulate", "--protocol", "ranking", "--subjects", "4", "--seed", "7")
        obj = self.json_ok(*args, "--out", whole, "--json")
        self.assertTrue(obj["complete"])
        self.assertEqual(obj["planned_trials"], 12)
        obj = self.json_ok(*args, "--out", parts, "--stop-after", "5", "--json")
        self.assertFalse(obj["complete"])
        self.assertEqual(obj["new_trials"], 5)
        with open(parts, "a") as f:
            f.write("6,S02,3,SS2-SS1")  # torn write of the next trial
        obj = self.json_ok(*args, "--out", parts, "--json")
        self.assertEqual((obj["resumed_trials"], obj["new_trials"], obj["dropped_rows"]), (5, 7, 1))
        with open(whole) as a, open(parts) as b:
            self.assertEqual(a.read(), b.read())
        self.json_ok("psychophysics", "ranking", "--responses", whole, "--json")
        # A different seed's file is refused, not overwritten.
        self.bad_input("psychophysics", "simulate", "--protocol", "ranking", "--subjects", "4", "--seed", "8",
                       "--out", whole, "--json", mentions=("whole.csv:", "another session"))
        self.bad_input("psychophysics", "simulate", "--protocol", "staircase", "--out", whole, "--json",
                       mentions=("--protocol", "staircase"))

    def test_adaptive_sessions_resume_and_fit(self):
        # Staircases and QUEST answered by the observer: interrupted, resumed to the same file,
        # which `psychophysics fit` reads (stimulus = stiffness difference in N/m).
        d = self.tmpdir()
        for proto in ("staircase-1u2d", "staircase-1u3d", "quest"):
            whole, parts = os.path.join(d, proto + "-w.csv"), os.path.join(d, proto + "-p.csv")
            args = ("psychophysics", "simulate", "--protocol", proto, "--seed", "4")
            obj = self.json_ok(*args, "--out", whole, "--json")
            self.assertTrue(obj["complete"])
            self.assertIsNone(obj["planned_trials"])
            self.assertEqual(obj["procedure"]["procedure"], proto)
            self.assertTrue(obj["procedure"]["finished"])
            obj = self.json_ok(*args, "--out", parts, "--stop-after", "9", "--json")
            self.assertFalse(obj["complete"])
            obj = self.json_ok(*args, "--out", parts, "--json")
            self.assertEqual(obj["resumed_trials"], 9)
            with open(whole) as a, open(parts) as b:
                text = a.read()
                self.assertEqual(text, b.read())
            header = text.splitlines()[0]
            self.assertEqual(header, "trial,subject,procedure,standard_first,comparison_stiffness_N_per_m,"
                                     "stimulus,response,n_correct,n_total")
            fit = self.json_ok("psychophysics", "fit", "--data", whole, "--sigmoid", "weibull",
                               "--experiment", "2afc", "--reference", "118", "--json")
            self.assertEqual(sum(l["n_total"] for l in fit["levels"]), len(text.splitlines()) - 1)
            self.assertGreater(fit["jnd"], 0)
        # Another seed's file is refused.
        self.bad_input("psychophysics", "simulate", "--protocol", "quest", "--seed", "5",
                       "--out", os.path.join(d, "quest-w.csv"), "--json", mentions=("quest-w.csv:", "another session"))

    def test_reproduce_section_keys(self):
        out = self.tmpdir()
        obj = self.json_ok("reproduce", "psychophysics", "--quick", "--out", out, "--json")
        p = obj["psychophysics"]
        self.assertAlmostEqual(p["ranking"]["casr"]["total_accuracy"], 92 / 150, places=12)
        self.assertAlmostEqual(p["ranking"]["fyd"]["total_accuracy"], 0.82, places=12)
        self.assertAlmostEqual(p["ranking"]["fyd_vr"]["total_accuracy"], 0.84, places=12)
        for cond in ("casr", "fyd", "fyd_vr"):
            self.assertEqual(set(p["pairwise"][cond]["comparisons"]), {"SS1", "SS2", "SS4", "SS5"})
        figs = {f["id"]: f for f in obj["figures"]}
        for t in ("tab4.2.total", "tab4.3.total", "tab4.4.total"):
            # Recomputed from trials rebuilt out of the table itself: circular, the table is the input.
            self.assertEqual(figs[t]["kind"], "consistency")
            self.assertEqual(figs[t]["verdict"], "consistent")
        self.assertTrue(os.path.exists(os.path.join(out, "fig4_13.png")))
        self.assertTrue(os.path.exists(os.path.join(out, "fig4_13_psychometric.png")))
        # The psychometric fits of the reconstructed pairwise trials: the CLI gives the same
        # numbers from the levels file the report wrote.
        for cond in ("casr", "fyd", "fyd_vr"):
            f = p["psychometric_fits"][cond]
            self.assertEqual(figs[f"fig4.13.{cond}.jnd"]["kind"], "prediction")
            self.assertAlmostEqual(figs[f"fig4.13.{cond}.jnd"]["ours"], f["jnd"], places=9)
            self.assertAlmostEqual(f["weber_fraction"], f["jnd"] / 118.0, places=12)
            cli = self.json_ok("psychophysics", "fit", "--data", os.path.join(out, f"psychophysics_{cond}_levels.csv"),
                               "--sigmoid", "weibull", "--experiment", "2afc", "--bootstrap", "199",
                               "--seed", "413", "--json")
            self.assertAlmostEqual(cli["jnd"], f["jnd"], places=9)
            self.assertEqual(cli["ci95"], f["ci95"])
        cov = p["psychometric_coverage"]
        self.assertEqual(cov["runs"], 20)
        self.assertGreaterEqual(figs["psychometric.coverage.min"]["ours"], 0.75)
        # The pairwise sessions the report ran are response files the CLI reproduces.
        for cond in ("casr", "fyd", "fyd_vr"):
            again = self.json_ok("psychophysics", "pairwise", "--responses",
                                 os.path.join(out, f"psychophysics_{cond}_pairwise.csv"), "--json")
            self.assertEqual(again["comparisons"], p["pairwise"][cond]["comparisons"])
