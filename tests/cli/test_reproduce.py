"""Contract of `bioaware reproduce`, --help and --version."""
import json
import os

from clitest import CliTestCase, run


class ReproduceCli(CliTestCase):
    def test_version_and_help(self):
        rc, out, _ = run("--version")
        self.assertEqual(rc, 0)
        self.assertTrue(out.startswith("bioaware "))
        rc, out, _ = run("--help")
        self.assertEqual(rc, 0)
        self.assertIn("reproduce", out)
        rc, out, _ = run("reproduce", "--help")
        self.assertEqual(rc, 0)
        self.assertIn("--out", out)

    def test_unknown_section_is_bad_input(self):
        self.bad_input("reproduce", "no_such_section", "--json", mentions=("no_such_section",))

    def test_unknown_subcommand_and_option(self):
        rc, _, _ = run("frobnicate")
        self.assertEqual(rc, 2)
        rc, _, _ = run("reproduce", "--no-such-flag")
        self.assertEqual(rc, 2)

    def test_quick_report_written(self):
        out_dir = self.tmpdir()
        obj = self.json_ok("reproduce", "--quick", "--out", out_dir, "--json", timeout=900)
        self.assertIn("figures", obj)
        with open(os.path.join(out_dir, "results.json")) as f:
            self.assertEqual(json.load(f)["figures"], obj["figures"])
        self.assertTrue(os.path.exists(os.path.join(out_dir, "index.html")))
        for fig in obj["figures"]:
            for key in ("id", "thesis", "ours", "unit", "better", "verdict"):
                self.assertIn(key, fig)
            # The verdict recomputed from its own fields (docs/reproduce.md).
            self.assertIn(fig["better"], ("lower", "higher", "fitted"))
            self.assertIsNotNone(fig["ours"], fig["id"])  # every figure is computed (finite)
            if fig["thesis"] is None:
                expect = "no thesis value"
            elif fig["better"] == "fitted":
                expect = "fitted to the thesis"
            elif fig["ours"] == fig["thesis"]:
                expect = "equal"
            else:
                ours_better = fig["ours"] < fig["thesis"] if fig["better"] == "lower" else fig["ours"] > fig["thesis"]
                expect = "ours better" if ours_better else "thesis better"
            self.assertEqual(fig["verdict"], expect, fig["id"])
        by_id = {fig["id"]: fig for fig in obj["figures"]}
        self.assertEqual(by_id["sec2.3-grip-force"]["better"], "fitted")
        # The SoftHand's trials in MuJoCo (issue 17): predictions beside the quasi-static figures.
        for fid, thesis in (("sec2.3-grip-force.mujoco", 26.5), ("sec2.3-holding-torque.mujoco", 3.25)):
            self.assertEqual((by_id[fid]["kind"], by_id[fid]["regime"]), ("prediction", "mujoco"), fid)
            self.assertEqual(by_id[fid]["thesis"], thesis, fid)
            self.assertGreater(by_id[fid]["ours"], 0, fid)
        with open(os.path.join(out_dir, "hands_view.json")) as f:
            view = json.load(f)
        self.assertEqual(len(view["views"]), 4)  # MuJoCo and quasi-static, cylinder and disk
        for v in view["views"]:
            self.assertEqual(set(v["links"]), set(view["links"]))
            self.assertIn(v["object"]["name"], ("cylinder_45mm", "disk_95mm"))
