"""Contract of `bioaware bridge` and serve's ft_sensor: dds at the command line: bad options and
configurations exit 2 naming the field and the value, before anything joins DDS; a timed run
prints one JSON summary counting the samples per topic (on the loopback-only configuration)."""
import os
import time

from clitest import CliTestCase, SRC, run

# DDS on this machine only (tests/network/cyclonedds-loopback.xml), a tag of this run.
DDS_ENV = {"CYCLONEDDS_URI": "file://" + os.path.abspath(os.path.join(SRC, "tests/network/cyclonedds-loopback.xml")),
           "BIOAWARE_DDS_TAG": f"cli-{os.getpid()}-{time.time_ns()}"}


def without_network():
    """True when this bioaware was built with -DBIOAWARE_NETWORK=OFF (no bridge, no ft_sensor: dds)."""
    _, _, err = run("bridge", "--domain", "999")
    return "without the network module" in err or "unknown subcommand bridge" in err


def write_config(test, text):
    cfg = os.path.join(test.tmpdir(), "c.yaml")
    with open(cfg, "w") as f:
        f.write(text)
    return cfg


class BridgeCli(CliTestCase):
    def setUp(self):
        if without_network():
            self.skipTest("built without the network module")

    def test_bad_options_name_the_option(self):
        self.bad_input("bridge", "--source", "camera", "--duration-s", "1", mentions=("--source", "camera"), env=DDS_ENV)
        self.bad_input("bridge", "--domain", "233", mentions=("--domain", "233"), env=DDS_ENV)
        self.bad_input("bridge", "--domain", "-1", mentions=("--domain",), env=DDS_ENV)
        self.bad_input("bridge", "--duration-s", "-2", mentions=("--duration-s",), env=DDS_ENV)
        self.bad_input("bridge", "--source", "netft", mentions=("netft.host",), env=DDS_ENV)

    def test_bad_configurations_name_the_field(self):
        cases = [("ft_sensor: netft\n", ("netft.host",)),
                 ("ft_sensor: netft\nnetft: {host: \"127.0.0.1:99999\"}\n", ("netft.host", "port")),
                 ("device: fyd3\n", ("device", "fyd3")),
                 ("vsa_model: no_such_vsa\n", ("vsa_model", "no_such_vsa")),
                 ("ft_sensor: dds\n", ("ft_sensor", "dds")),
                 ("bridge_rate: 5\n", ("bridge_rate",))]
        for text, mentions in cases:
            with self.subTest(config=text):
                self.bad_input("bridge", "--config", write_config(self, text), "--duration-s", "1", mentions=mentions, env=DDS_ENV)

    def test_timed_run_counts_the_samples_per_topic(self):
        out = self.json_ok_env("bridge", "--domain", "90", "--duration-s", "1", "--json")
        self.assertEqual(out["ended_by"], "duration")
        for topic in ("/bioaware/ft/wrench", "/bioaware/ft/contact", "/bioaware/vsa/joint_state",
                      "/bioaware/vsa/impedance", "/bioaware/fyd2/state"):
            self.assertGreater(out["samples"][topic], 0, topic)
        self.assertEqual(out["types"]["/bioaware/ft/contact"], "geometry_msgs/msg/PointStamped")
        self.assertEqual(out["commands"]["received"], 0)

    def json_ok_env(self, *args):
        import json
        rc, out, err = run(*args, env=DDS_ENV, timeout=120)
        self.assertEqual(rc, 0, err)
        lines = [l for l in out.splitlines() if l.strip()]
        self.assertEqual(len(lines), 1, out)
        return json.loads(lines[0])


class ServeDdsConfig(CliTestCase):
    def setUp(self):
        if without_network():
            self.skipTest("built without the network module")

    def test_bad_dds_keys_name_the_field(self):
        cases = [("topic: /bioaware/ft/wrench\n", ("topic", "ft_sensor: dds")),
                 ("domain: 3\n", ("domain", "ft_sensor: dds")),
                 ("ft_sensor: dds\ntopic: bioaware/ft\n", ("topic", "bioaware/ft")),
                 ("ft_sensor: dds\ntopic: /bio-aware\n", ("topic", "/bio-aware")),
                 ("ft_sensor: dds\ndomain: 300\n", ("domain", "300")),
                 ("ft_sensor: ddss\n", ("ft_sensor", "ddss"))]
        for text, mentions in cases:
            with self.subTest(config=text):
                d = self.tmpdir()
                self.bad_input("serve", "--config", write_config(self, text), "--bind", "127.0.0.1:0", "--record", d,
                               "--duration-s", "1", mentions=mentions, env=DDS_ENV)
                self.assertEqual(os.listdir(d), [], "a refused configuration records nothing")


class BridgeDevices(CliTestCase):
    """Every device of the session through the bridge, and the options' extremes."""

    def setUp(self):
        if without_network():
            self.skipTest("built without the network module")

    def test_the_simulated_fyd_is_bridged(self):
        rc, out, err = run("bridge", "--config", write_config(self, "device: fyd-sim\nvsa: none\nft_sensor: none\n"),
                           "--domain", "91", "--duration-s", "1", "--json", env=DDS_ENV, timeout=120)
        self.assertEqual(rc, 0, err)
        import json
        summary = json.loads(out)
        self.assertGreater(summary["samples"]["/bioaware/fyd2/state"], 0)
        self.assertNotIn("/bioaware/ft/wrench", summary["samples"])  # ft_sensor: none
        self.assertEqual([s["kind"] for s in summary["sources"]], ["fyd"])

    def test_numeric_options_at_their_extremes_exit_0_or_2(self):
        from clitest import EXTREMES, exit_status_bounded
        for opt in ("--domain", "--duration-s"):
            for value in EXTREMES:
                with self.subTest(option=opt, value=value):
                    other = ["--duration-s", "0.5"] if opt == "--domain" else ["--domain", "92"]
                    rc, err = exit_status_bounded(["bridge", opt, value, *other], env=DDS_ENV, timeout=30)
                    self.assertIn(rc, (0, 2), err)
                    self.assertNotIn("internal error", err)

    def test_help_states_counts_and_units(self):
        _, out, _ = run("bridge", "--help")
        for words in ("0..232", "0..1e8", "sim | netft"):
            self.assertIn(words, out)
