"""The launcher (apps/bioaware/main.cpp): the overview and --version without any command's
library, each command's library loaded only when it runs, with only what it needs."""
import re

from clitest import CliTestCase, run

HEAVY = ("libopencv_", "libmujoco", "libddsc", "libgst", "libavcodec")


def loaded_libraries(*args):
    """The shared objects the dynamic loader opened for `bioaware ARGS` (LD_DEBUG=files)."""
    rc, out, err = run(*args, env={"LD_DEBUG": "files"})
    files = re.findall(r"file=(\S+?)\s+\[\d+\];\s+(?:needed|dynamically loaded)", err)
    return rc, out, sorted({f.rsplit("/", 1)[-1] for f in files})


class Launcher(CliTestCase):
    def commands(self):
        rc, out, _ = run("--help")
        self.assertEqual(rc, 0)
        listed = out.split("Subcommands:")[1]
        return re.findall(r"^  ([a-z]+) ", listed, re.M)

    def test_the_overview_lists_every_command_and_each_has_its_library(self):
        names = self.commands()
        for expected in ("reproduce", "kinematics", "grasp", "impedance", "softness", "psychophysics", "ftsense"):
            self.assertIn(expected, names)
        for name in names:
            rc, out, err = run(name, "--help")
            self.assertEqual(rc, 0, f"{name} --help: {err}")
            self.assertIn(f"bioaware {name}", out, name)

    def test_version_and_overview_load_no_command_library(self):
        for args in (("--version",), ("--help",)):
            rc, out, libs = loaded_libraries(*args)
            self.assertEqual(rc, 0)
            self.assertFalse([l for l in libs if "bioaware_cli_" in l or l.startswith(HEAVY)], (args, libs))
            self.assertLessEqual(len(libs), 12, (args, libs))

    def test_a_command_loads_only_its_own_library(self):
        rc, out, libs = loaded_libraries("psychophysics", "ci", "--successes", "3", "--trials", "10",
                                         "--level", "0.95", "--method", "wilson", "--json")
        self.assertEqual(rc, 0)
        self.assertIn("libbioaware_cli_psychophysics.so", libs)
        self.assertFalse([l for l in libs if l.startswith(HEAVY)], libs)
        self.assertFalse([l for l in libs if "bioaware_cli_" in l and "psychophysics" not in l], libs)

    def test_errors_keep_their_exit_status_across_the_launcher(self):
        rc, _, err = run("frobnicate")
        self.assertEqual(rc, 2)
        self.assertIn("unknown subcommand frobnicate", err)
        rc, _, err = run("kinematics", "frobnicate")
        self.assertEqual(rc, 2)
        self.assertIn("unknown subcommand kinematics frobnicate", err)
        rc, _, err = run()
        self.assertEqual(rc, 2)
        rc, _, err = run("--verbose", "psychophysics", "ci", "--successes", "3", "--trials", "2",
                         "--level", "0.95", "--method", "wilson", "--json")
        self.assertEqual(rc, 2, err)
        self.assertIn("error: ", err)
