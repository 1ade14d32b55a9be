"""Contract of `bioaware devices`: `simulate qbmove|softhand --link PATH` answers the qbrobotics
protocol on a pty until SIGINT/SIGTERM, then removes PATH and prints frames served and rejected;
`probe --port PATH` lists what answers (id, kind, info text, measurements); the truth file has
the columns `impedance simulate --truth` writes; bad options exit 2 naming the option."""
import csv
import json
import os
import select
import signal
import struct
import subprocess
import time

from clitest import BIN, EXTREMES, SRC, CliTestCase, exit_status_bounded, run


def frame(dev_id, command, payload=b""):
    """A host frame as qbAPI builds it: '::', id, length, command, payload, XOR checksum."""
    body = bytes([command]) + payload
    chk = 0
    for b in body:
        chk ^= b
    return b"::" + bytes([dev_id, len(body) + 1]) + body + bytes([chk])


class Simulator:
    """`devices simulate KIND --link PATH ...` in the background, PATH waited for."""

    def __init__(self, test, kind, *args):
        self.link = os.path.join(test.tmpdir(), "qb")
        self.proc = subprocess.Popen([BIN, "devices", "simulate", kind, "--link", self.link, "--json", *args],
                                     stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=SRC)
        deadline = time.time() + 20
        while not os.path.islink(self.link):
            if self.proc.poll() is not None or time.time() > deadline:
                raise AssertionError("simulator did not start: " + self.proc.stderr.read())
            time.sleep(0.05)

    def finish(self, sig=signal.SIGINT):
        self.proc.send_signal(sig)
        out, err = self.proc.communicate(timeout=30)
        return self.proc.returncode, out, err


class DevicesCli(CliTestCase):
    def test_a_simulated_qbmove_is_probed_and_its_truth_written(self):
        truth = os.path.join(self.tmpdir(), "truth.csv")
        sim = Simulator(self, "qbmove", "--id", "7", "--truth", truth)
        try:
            out = self.json_ok("devices", "probe", "--port", sim.link, "--id", "7", "--json")
            self.assertEqual(len(out["devices"]), 1)
            d = out["devices"][0]
            self.assertEqual((d["id"], d["kind"]), (7, "qbmove"))
            self.assertIn("ID: 7", d["info"])
            self.assertEqual(len(d["measurements_ticks"]), 3)  # motor 1, motor 2, shaft
            self.assertEqual(len(d["measurements_rad"]), 3)
            self.assertEqual(d["currents_mA"], [0, 0])  # off: no current
            self.assertEqual(d["activation"], 0)
            # Scanning every id finds the same device and only it.
            scan = self.json_ok("devices", "probe", "--port", sim.link, "--timeout-ms", "10", "--json")
            self.assertEqual([x["id"] for x in scan["devices"]], [7])
            # A wrong id: nothing answers, named.
            self.bad_input("devices", "probe", "--port", sim.link, "--id", "8", "--timeout-ms", "20", mentions=("--id", "8"))
            time.sleep(0.3)
        finally:
            code, out, err = sim.finish(signal.SIGTERM)
        self.assertEqual(code, 0, err)
        summary = json.loads(out)
        self.assertEqual(summary["signal"], signal.SIGTERM)
        self.assertGreater(summary["frames_served"], 5)
        self.assertGreaterEqual(summary["rejected"]["other_id"], 253)  # the scan's other ids, and id 8's
        self.assertEqual(summary["frames_rejected"], sum(summary["rejected"].values()))
        self.assertFalse(os.path.lexists(sim.link), "the link is removed at the end")
        with open(truth) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual(list(rows[0].keys()), ["t_s", "stiffness_Nm_per_rad", "damping_Nms_per_rad", "inertia_kgm2"])
        self.assertEqual(len(rows), summary["truth_rows"])
        self.assertGreater(len(rows), 500)  # every 1 ms of simulated time
        t = [float(r["t_s"]) for r in rows]
        self.assertTrue(all(b > a for a, b in zip(t, t[1:])))
        self.assertAlmostEqual(t[1] - t[0], 1e-3, places=9)
        # At rest without co-contraction: the user guide's a1 k1 + a2 k2 (models/vsa/qbmove.yaml).
        self.assertAlmostEqual(float(rows[0]["stiffness_Nm_per_rad"]), 0.0026 * 8.9995 + 0.0011 * 8.9989, places=9)

    def test_the_firmware_drops_a_bad_checksum_and_answers_only_its_id(self):
        sim = Simulator(self, "qbmove")
        try:
            fd = os.open(sim.link, os.O_RDWR | os.O_NOCTTY)
            os.write(fd, frame(1, 132)[:-1] + b"\x00")  # GetMeasurements, wrong checksum: dropped
            os.write(fd, frame(2, 0))                   # a ping for id 2: ignored
            os.write(fd, b"\x17::\x3a")                 # garbage: a header announcing ':' = 58 bytes ...
            os.write(fd, frame(1, 132))                 # ... which swallow this GetMeasurements, answered
                                                        # once the line is quiet (the frame inside re-scanned)
            deadline, got = time.time() + 5, b""
            while len(got) < 12 and time.time() < deadline:
                if select.select([fd], [], [], 0.1)[0]:
                    got += os.read(fd, 64)
            os.close(fd)
        finally:
            code, out, err = sim.finish()
        self.assertEqual(code, 0, err)
        # ':' ':' id 1, length 8, command 132, three big-endian int16 measurements, checksum.
        self.assertEqual(got[:5], b"::\x01\x08\x84")
        struct.unpack(">hhh", got[5:11])
        summary = json.loads(out)
        self.assertEqual(summary["rejected"]["bad_checksum"], 1)
        self.assertEqual(summary["rejected"]["other_id"], 1)
        self.assertEqual(summary["frames_served"], 1)

    def test_a_simulated_softhand_closes_on_its_inputs(self):
        sim = Simulator(self, "softhand", "--id", "3")
        try:
            out = self.json_ok("devices", "probe", "--port", sim.link, "--id", "3", "--json")
            self.assertEqual(out["devices"][0]["kind"], "softhand")
            fd = os.open(sim.link, os.O_RDWR | os.O_NOCTTY)
            os.write(fd, frame(3, 128, b"\x03"))                      # activate
            os.write(fd, frame(3, 130, struct.pack(">hh", 9500, 0)))  # 50 % of 19000 ticks
            time.sleep(4.0)
            os.close(fd)
            out = self.json_ok("devices", "probe", "--port", sim.link, "--id", "3", "--json")
            ticks = out["devices"][0]["measurements_ticks"][0]
            self.assertAlmostEqual(ticks, 9500, delta=200)
            self.assertGreater(out["devices"][0]["currents_mA"][0], 0)  # the bands' pull on the motor
        finally:
            code, _, err = sim.finish()
        self.assertEqual(code, 0, err)

    def test_bad_options_name_the_option(self):
        d = self.tmpdir()
        link = os.path.join(d, "x")
        self.bad_input("devices", "simulate", "qbmov", "--link", link, mentions=("kind", "qbmov"))
        self.bad_input("devices", "simulate", "softhand", "--link", link, "--truth", os.path.join(d, "t.csv"),
                       mentions=("--truth", "qbmove"))
        self.bad_input("devices", "simulate", "qbmove", "--link", link, "--model", "no_such_model", mentions=("--model",))
        self.bad_input("devices", "simulate", "qbmove", "--link", os.path.join(d, "no", "dir", "x"), mentions=("--link",))
        with open(os.path.join(d, "file"), "w") as f:
            f.write("x")
        self.bad_input("devices", "simulate", "qbmove", "--link", os.path.join(d, "file"), mentions=("--link", "no symlink"))
        self.bad_input("devices", "probe", "--port", "/dev/no-such-qb-port", mentions=("--port", "/dev/no-such-qb-port"))
        self.bad_input("devices", "probe", "--port", "/dev/null", "--baud", "1234", mentions=("--baud", "1234"))
        self.bad_input("devices", "probe", "--port", "/dev/null", mentions=("--port",))  # not a serial port
        self.bad_input("devices", "frobnicate", mentions=("frobnicate",))

    def test_numeric_options_at_their_extremes_exit_0_or_2(self):
        d = self.tmpdir()
        for value in EXTREMES:
            for opt in ("--id", "--timeout-ms", "--baud"):
                with self.subTest(option=opt, value=value):
                    rc, err = exit_status_bounded(["devices", "probe", "--port", "/dev/no-such-qb-port", opt, value])
                    self.assertIn(rc, (0, 2), err)
                    self.assertNotIn("internal error", err)
            for opt, other in (("--id", ["--duration-s", "0.5"]), ("--duration-s", ["--id", "1"])):
                with self.subTest(option=opt, value=value):
                    # --duration-s 0 means until a signal: SIGINT after 3 s ends it with exit 0.
                    rc, err = exit_status_bounded(["devices", "simulate", "qbmove", "--link", os.path.join(d, "x" + value),
                                                   opt, value, *other], timeout=3)
                    self.assertIn(rc, (0, 2), err)
                    self.assertNotIn("internal error", err)

    def test_help_states_counts_orders_and_units(self):
        _, out, _ = run("devices", "simulate", "--help")
        for words in ("1..255", "t_s", "stiffness_Nm_per_rad", "inertia_kgm2", "steady clock"):
            self.assertIn(words, out)
        _, out, _ = run("devices", "probe", "--help")
        for words in ("1..255", "1..254", "1..1000 ms", "460800"):
            self.assertIn(words, out)
