"""Contract of `bioaware serve`: bad options exit 2 naming the option; a timed session
prints one JSON summary whose recording holds every tick."""
import os

from clitest import CliTestCase


class ServeCli(CliTestCase):
    def test_timed_session_records_every_tick(self):
        d = self.tmpdir()
        out = self.json_ok("serve", "--bind", "127.0.0.1:0", "--record", d, "--duration-s", "1", "--json")
        self.assertGreater(out["ticks"], 0)
        self.assertEqual(out["recorded_samples"], out["ticks"])
        self.assertEqual(out["record_dropped"], 0)
        self.assertTrue(os.path.isfile(out["csv"]) and os.path.isfile(out["mat"]))

    def test_bad_options(self):
        self.bad_input("serve", "--bind", "0.0.0.0:0", "--duration-s", "1", mentions=("--token",))
        self.bad_input("serve", "--bind", "localhost", mentions=("--bind",))
        self.bad_input("serve", "--bind", "nohost:80", mentions=("--bind", "nohost"))
        self.bad_input("serve", "--bind", "127.0.0.1:99999", mentions=("--bind", "port"))
        self.bad_input("serve", "--bind", "127.0.0.1:0", "--token", "short", mentions=("--token",))
        self.bad_input("serve", "--max-clients", "0", mentions=("--max-clients",))
        self.bad_input("serve", "--duration-s", "-1", mentions=("--duration-s",))

    def test_bad_config_names_the_field(self):
        d = self.tmpdir()
        cfg = os.path.join(d, "c.yaml")
        with open(cfg, "w") as f:
            f.write("controller: fancy\n")
        self.bad_input("serve", "--config", cfg, "--bind", "127.0.0.1:0", mentions=("controller", "fancy"))
