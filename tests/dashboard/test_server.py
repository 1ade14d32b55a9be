"""Contract of `bioaware serve` over raw sockets: hello and samples, malformed and oversized
messages, commands beyond the device's limits, vanishing clients, the client limit, the
token, and a recording that keeps every sample through SIGINT (CSV and .mat)."""
import csv
import json
import os
import re
import signal
import socket
import struct
import subprocess
import sys
import tempfile
import time
import unittest
import urllib.request

sys.path.insert(0, os.path.dirname(__file__))
from wsclient import WS, HandshakeRefused  # noqa: E402

BIN = None


class Serve:
    """A server on a free loopback port (or `bind`), its recording in a temporary directory."""

    def __init__(self, *args, bind="127.0.0.1:0"):
        self.dir = tempfile.mkdtemp(prefix="bioaware-serve-")
        self.proc = subprocess.Popen([BIN, "serve", "--bind", bind, "--record", self.dir, "--json", *args],
                                     stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        line = self.proc.stderr.readline()
        m = re.search(r":(\d+)/", line)
        if not m:
            self.proc.kill()
            raise AssertionError("server did not start: " + line + self.proc.stderr.read())
        self.port = int(m.group(1))

    def state(self):
        with urllib.request.urlopen(f"http://127.0.0.1:{self.port}/api/state", timeout=5) as r:
            return json.loads(r.read())

    def ws(self):
        return WS(self.port)

    def finish(self, sig=signal.SIGINT):
        self.proc.send_signal(sig)
        out, err = self.proc.communicate(timeout=30)
        return self.proc.returncode, out, err


def ready(ws):
    hello = ws.recv("hello")
    return hello


def reply(ws, msg_id):
    for _ in range(500):
        m = ws.recv()
        if m["type"] == "reply" and m["id"] == msg_id:
            return m
        if m["type"] == "error":
            return m
    raise AssertionError("no reply")


class Protocol(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.s = Serve("--max-clients", "4")

    @classmethod
    def tearDownClass(cls):
        cls.s.finish()

    def test_hello_then_samples_with_loop_rate(self):
        ws = self.connect_retrying()
        hello = ready(ws)
        self.assertEqual(hello["devices"][0]["name"], "FYD-2")
        self.assertEqual([s["name"] for s in hello["fyd"]["specimens"]], ["SS1", "SS2", "SS3", "SS4", "SS5"])
        b = ws.recv("samples")
        self.assertGreater(len(b["t_s"]), 0)
        self.assertEqual(len(b["t_s"]), len(b["force_N"]))
        deadline = time.time() + 10
        while b["status"]["loop_rate_Hz"] == 0.0 and time.time() < deadline:  # measured over 1 s windows
            b = ws.recv("samples")
        self.assertGreater(b["status"]["loop_rate_Hz"], 500.0)  # loose: a shared CI machine
        self.assertIn("worst_period_ms", b["status"])
        ws.close()

    def test_malformed_messages_get_errors_and_change_nothing(self):
        ws = self.connect_retrying()
        ready(ws)
        before = self.s.state()
        cases = [
            ("not json", "message"), ("[1, 2]", "message"), ('{"type": 5}', "type"), ('{"kind": "start"}', "type"),
            ('{"type": "launch"}', "type"), ('{"type": "start", "extra": 1}', "extra"),
            ('{"type": "configure", "stiffness_N_per_mm": "abc"}', "stiffness_N_per_mm"),
            ('{"type": "configure", "stiffness_N_per_mm": 1e999}', "message"),  # not a JSON double
            ('{"type": "configure"}', "configure"),
            ('{"type": "configure", "specimen": "SS1", "xi_N_per_mm4": 1e-4}', "configure"),
            ('{"type": "configure", "specimen": "SS9"}', "specimen"),
            ('{"type": "press", "count": 1.5}', "count"), ('{"type": "press", "force_N": true}', "force_N"),
            ('{"type": "manual", "stretch_deg": null}', "stretch_deg"), ('{"type": "start", "id": -3}', "id"),
            ('{"type": "start", "token": 7}', "token"),
        ]
        for text, field in cases:
            with self.subTest(text=text):
                ws.send(text)
                m = ws.recv("error")
                self.assertEqual(m["field"], field, m)
        ws.send_frame(b"\x00\x01binary", opcode=2)
        self.assertEqual(ws.recv("error")["field"], "message")
        after = self.s.state()
        for k in ("state", "mode", "safety"):
            self.assertEqual(before[k], after[k])
        ws.send({"type": "ping", "id": 9})
        self.assertEqual(ws.recv("pong")["id"], 9)  # the connection survived all of it
        ws.close()

    def test_oversized_messages(self):
        ws = self.connect_retrying()
        ready(ws)
        ws.send('{"type": "ping", "pad": "' + "x" * 5000 + '"}')  # beyond 4 KiB: error, still open
        self.assertIn("too large", ws.recv("error")["error"])
        ws.send({"type": "ping", "id": 1})
        self.assertEqual(ws.recv("pong")["id"], 1)
        ws.send("x" * 200000)  # beyond the 64 KiB frame limit: closed with 1009
        code = None
        try:
            while True:
                op, payload = ws.recv_frame()
                if op == 8:
                    code = struct.unpack(">H", payload[:2])[0]
                    break
        except (ConnectionError, OSError):
            pass
        self.assertIn(code, (1009, None))
        ws.sock.close()
        self.assertEqual(self.s.state()["type"], "state")  # the server lives on

    def test_commands_beyond_the_limits_are_refused_by_the_loop(self):
        ws = self.connect_retrying()
        hello = ready(ws)
        lim = hello["limits"]
        ws.send({"type": "configure", "stiffness_N_per_mm": lim["stiffness_N_per_mm"][1] * 10, "id": 11})
        r = reply(ws, 11)
        self.assertFalse(r["accepted"])
        self.assertIn("beyond", r["reason"])
        ws.send({"type": "manual", "stretch_deg": 120.0, "id": 12})
        self.assertFalse(reply(ws, 12)["accepted"])
        ws.send({"type": "press", "id": 13})
        self.assertIn("not running", reply(ws, 13)["reason"])
        ws.send({"type": "start", "id": 14})
        self.assertTrue(reply(ws, 14)["accepted"])
        ws.send({"type": "press", "force_N": 100.0, "id": 15})
        self.assertIn("force", reply(ws, 15)["reason"])
        ws.send({"type": "press", "count": 1000, "id": 16})
        self.assertFalse(reply(ws, 16)["accepted"])
        ws.send({"type": "configure", "specimen": "SS3", "id": 17})
        self.assertTrue(reply(ws, 17)["accepted"])
        init = ws.recv("init")
        self.assertEqual(init["specimen"], "SS3")
        self.assertAlmostEqual(init["stiffness_N_per_mm"], 0.118, places=9)
        ws.send({"type": "stop", "id": 18})
        self.assertTrue(reply(ws, 18)["accepted"])
        ws.close()

    def test_clients_that_vanish(self):
        for _ in range(3):
            ws = self.connect_retrying()
            ws.sock.close()  # no close frame
        raw = socket.create_connection(("127.0.0.1", self.s.port))
        raw.sendall(b"GET /ws HTTP/1.1\r\nHost: x\r\nUpgrade: websocket\r\n")  # half a handshake
        raw.close()
        ws = self.connect_retrying()
        ready(ws)
        ws.sock.shutdown(socket.SHUT_RDWR)  # vanish mid-stream
        ws.sock.close()
        time.sleep(0.5)
        ws = self.connect_retrying()
        ready(ws)
        ws.send({"type": "ping", "id": 3})
        self.assertEqual(ws.recv("pong")["id"], 3)
        ws.close()

    def connect_retrying(self):
        deadline = time.time() + 15   # generous: the sanitizer build notices closed sockets slowly
        while True:  # clients of the other tests may take a moment to be gone
            try:
                return self.s.ws()
            except HandshakeRefused:
                if time.time() > deadline:
                    raise
                time.sleep(0.1)

    def test_many_clients_are_bounded(self):
        clients = [self.connect_retrying() for _ in range(4)]
        for c in clients:
            ready(c)
        with self.assertRaises(HandshakeRefused) as e:
            self.s.ws()
        self.assertEqual(e.exception.status, 503)
        clients[0].close()
        again = self.connect_retrying()
        ready(again)
        for c in clients[1:] + [again]:
            c.close()

    def test_http_paths(self):
        for path, code in (("/../../etc/passwd", 400), ("/nope.js", 404)):
            with self.subTest(path=path):
                req = urllib.request.Request(f"http://127.0.0.1:{self.s.port}{path}")
                try:
                    urllib.request.urlopen(req, timeout=5)
                    got = 200
                except urllib.error.HTTPError as err:
                    got = err.code
                self.assertEqual(got, code)
        with urllib.request.urlopen(f"http://127.0.0.1:{self.s.port}/api/frame.png", timeout=5) as r:
            self.assertEqual(r.read()[:8], b"\x89PNG\r\n\x1a\n")


class Token(unittest.TestCase):
    def test_non_loopback_bind_requires_a_token(self):
        p = subprocess.run([BIN, "serve", "--bind", "0.0.0.0:0", "--duration-s", "1"], capture_output=True, text=True, timeout=30)
        self.assertEqual(p.returncode, 2)
        self.assertIn("--token", p.stderr)

    def test_every_control_message_carries_the_token(self):
        s = Serve("--token", "s3cret-token", bind="0.0.0.0:0")
        try:
            ws = s.ws()
            self.assertTrue(ready(ws)["token_required"])
            ws.send({"type": "start", "id": 1})
            self.assertEqual(ws.recv("error")["field"], "token")
            ws.send({"type": "configure", "specimen": "SS2", "token": "wrong-token!", "id": 2})
            m = ws.recv("error")
            self.assertEqual(m["field"], "token")
            self.assertEqual(s.state()["state"], "idle")
            ws.send({"type": "start", "token": "s3cret-token", "id": 3})
            self.assertTrue(reply(ws, 3)["accepted"])
            ws.send({"type": "stop", "id": 4})  # stop always works, token or not
            self.assertTrue(reply(ws, 4)["accepted"])
            ws.close()
        finally:
            s.finish()


def read_mat_columns(path):
    """Name -> number of rows of each double variable of an uncompressed MAT 5 file
    (an independent reader of the format, no scipy)."""
    with open(path, "rb") as f:
        data = f.read()
    assert data[126:128] == b"IM", "not little-endian MAT 5"
    pos, out = 128, {}
    while pos + 8 <= len(data):
        dtype, nbytes = struct.unpack("<II", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + nbytes]
        pos += 8 + nbytes + ((8 - nbytes % 8) % 8)
        assert dtype == 14, "expected miMATRIX"
        sub, fields = 0, []
        while sub < len(body):
            t, n = struct.unpack("<II", body[sub:sub + 8])
            if t >> 16:  # small element: n and type packed in 4 bytes
                n, t = t >> 16, t & 0xFFFF
                fields.append(body[sub + 4:sub + 4 + n])
                sub += 8
            else:
                fields.append(body[sub + 8:sub + 8 + n])
                sub += 8 + n + ((8 - n % 8) % 8)
        dims = struct.unpack("<%di" % (len(fields[1]) // 4), fields[1])
        values = struct.unpack("<%dd" % (len(fields[3]) // 8), fields[3])
        out[fields[2].decode()] = (dims, values)
    return out


class Recording(unittest.TestCase):
    def test_sigint_loses_no_sample(self):
        s = Serve()
        ws = s.ws()
        ready(ws)
        ws.send({"type": "start", "id": 1})
        reply(ws, 1)
        ws.send({"type": "press", "force_N": 2.0, "id": 2})
        reply(ws, 2)
        time.sleep(1.5)
        ws.sock.close()  # the browser vanishes; then Ctrl-C
        code, out, err = s.finish(signal.SIGINT)
        self.assertEqual(code, 0, err)
        summary = json.loads(out)
        self.assertEqual(summary["signal"], signal.SIGINT)
        self.assertEqual(summary["record_dropped"], 0)
        self.assertEqual(summary["recorded_samples"], summary["ticks"])
        with open(summary["csv"]) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual(len(rows), summary["ticks"])
        self.assertEqual([int(float(r["tick"])) for r in rows], list(range(len(rows))))
        for unit_col in ("t_s", "force_N", "area_mm2", "depth_est_mm", "stretch_cmd_deg", "motor1_deg"):
            self.assertIn(unit_col, rows[0])
        self.assertGreater(max(float(r["force_N"]) for r in rows), 0.5)  # the press is in it
        mat = read_mat_columns(summary["mat"])
        self.assertEqual(set(mat), set(rows[0].keys()))
        dims, ticks = mat["tick"]
        self.assertEqual(dims, (len(rows), 1))
        self.assertEqual(list(ticks), list(range(len(rows))))
        forces = mat["force_N"][1]
        self.assertAlmostEqual(forces[-1], float(rows[-1]["force_N"]), places=5)


class Psychophysics(unittest.TestCase):
    """The Psychophysics page's messages: malformed answers refused, a session answered, its
    CSV re-analysed by `bioaware psychophysics` to the same numbers the page shows."""

    @classmethod
    def setUpClass(cls):
        cls.s = Serve()

    @classmethod
    def tearDownClass(cls):
        cls.s.finish()

    def error(self, ws, msg):
        ws.send(msg)
        return ws.recv("error")

    def cli(self, kind, path):
        out = subprocess.run([BIN, "psychophysics", kind, "--responses", path, "--json"],
                             capture_output=True, text=True, timeout=30)
        self.assertEqual(out.returncode, 0, out.stderr)
        return json.loads(out.stdout)

    def test_pairwise_session_malformed_answers_and_cli_reanalysis(self):
        ws = self.s.ws()
        hello = ready(ws)
        self.assertIsNone(hello["psychophysics"]["mode"])
        m = self.error(ws, {"type": "psy_answer", "trial": 1, "softer_interval": 1})
        self.assertEqual(m["field"], "trial")
        self.assertIn("no psychophysics session", m["error"])
        for msg, field in [({"type": "psy_start", "mode": "pairwise"}, "subject"),
                           ({"type": "psy_start", "mode": "odd", "subject": "s1"}, "mode"),
                           ({"type": "psy_start", "mode": "pairwise", "subject": "s1", "repetitions": 99}, "repetitions")]:
            self.assertEqual(self.error(ws, msg)["field"], field, msg)
        ws.send({"type": "psy_start", "mode": "pairwise", "subject": "s1", "seed": 7, "id": 4})
        p = ws.recv("psy")
        self.assertEqual((p["id"], p["trials"], p["answered"]), (4, 4, 0))
        for msg, field in [({"type": "psy_answer", "trial": 1, "softer_interval": 3}, "softer_interval"),
                           ({"type": "psy_answer", "trial": 1, "softer_interval": "1"}, "softer_interval"),
                           ({"type": "psy_answer", "trial": 2, "softer_interval": 1}, "trial"),
                           ({"type": "psy_answer", "trial": 1, "ranking": ["SS1", "SS2", "SS3", "SS4", "SS5"]}, "ranking"),
                           ({"type": "psy_answer", "trial": 1, "softer_interval": 1, "extra": 0}, "extra")]:
            self.assertEqual(self.error(ws, msg)["field"], field, msg)
        seen = set()
        while p["trial"] is not None:
            t = p["trial"]
            seen.update(t["intervals"])
            ws.send({"type": "psy_answer", "trial": t["trial"], "softer_interval": 2})
            p = ws.recv("psy")
        self.assertTrue(p["complete"])
        self.assertEqual(seen, {"SS1", "SS2", "SS3", "SS4", "SS5"})
        self.assertEqual(self.error(ws, {"type": "psy_answer", "trial": 5, "softer_interval": 1})["field"], "trial")
        cli = self.cli("pairwise", p["csv"])["comparisons"]
        for c in p["results"]["comparisons"]:
            self.assertAlmostEqual(cli[c["comparison"]]["mean_correct"], c["mean_correct"])
            self.assertEqual(cli[c["comparison"]]["wald_95"], c["wald_95"])
        self.assertEqual(sum(map(sum, p["results"]["confusion"]["counts"])), 4)
        ws.close()

    def test_ranking_session_cli_reanalysis(self):
        ws = self.s.ws()
        ready(ws)
        ws.send({"type": "psy_start", "mode": "ranking", "subject": "s2", "repetitions": 2, "seed": 3})
        p = ws.recv("psy")
        while p["trial"] is not None:
            ws.send({"type": "psy_answer", "trial": p["trial"]["trial"], "ranking": p["trial"]["presentation"]})
            p = ws.recv("psy")
        cli = self.cli("ranking", p["csv"])
        self.assertEqual(cli["confusion"], p["results"]["confusion"])
        self.assertEqual(cli["rankings"], 2)
        self.assertAlmostEqual(cli["total_accuracy"], p["results"]["total_accuracy"])
        ws.close()


if __name__ == "__main__":
    BIN = sys.argv.pop(1)
    unittest.main(verbosity=2)
