"""Helpers for CLI contract tests: run the binary, parse its one JSON object, check exits."""
import json
import os
import subprocess
import tempfile
import unittest

BIN = os.environ.get("BIOAWARE_BIN", "build/bin/bioaware")
SRC = os.environ.get("BIOAWARE_SRC", ".")


# For a command whose failure path runs OpenCV's camera-backend probing: under the sanitizer
# tree (make sanitize) that probing leaks libusb device lists inside Debian's libraries, from
# a module OpenCV unloads so no LSan suppression can name it (docs/reliability.md). Leak
# checking only is off for such a command; ASan and UBSan stay on.
NO_LEAK_CHECK = {"ASAN_OPTIONS": os.environ.get("ASAN_OPTIONS", "") + ":detect_leaks=0"}


def run(*args, stdin=None, timeout=300, env=None):
    """Runs `bioaware ARGS...` (extra environment `env`); returns (exit status, stdout, stderr)."""
    p = subprocess.run([BIN, *map(str, args)], input=stdin, capture_output=True, text=True,
                       timeout=timeout, cwd=SRC, env={**os.environ, **(env or {})})
    return p.returncode, p.stdout, p.stderr


class CliTestCase(unittest.TestCase):
    def json_ok(self, *args, stdin=None, timeout=300):
        """Runs with --json appended by the caller; asserts exit 0 and one JSON object."""
        rc, out, err = run(*args, stdin=stdin, timeout=timeout)
        self.assertEqual(rc, 0, f"exit {rc}; stderr: {err}")
        lines = [l for l in out.splitlines() if l.strip()]
        self.assertEqual(len(lines), 1, f"expected one JSON line on stdout, got: {out[:500]}")
        obj = json.loads(lines[0])
        self.assertIsInstance(obj, dict)
        return obj

    def bad_input(self, *args, stdin=None, mentions=(), env=None):
        """Asserts exit 2, nothing on stdout, and a message on stderr naming each of `mentions`."""
        rc, out, err = run(*args, stdin=stdin, env=env)
        self.assertEqual(rc, 2, f"expected exit 2, got {rc}; stderr: {err}")
        self.assertEqual(out.strip(), "", "bad input must print nothing on stdout")
        for m in mentions:
            self.assertIn(m, err)
        return err

    def tmpdir(self):
        d = tempfile.TemporaryDirectory()
        self.addCleanup(d.cleanup)
        return d.name


EXTREMES = ("0", "-1", str(2 ** 31), str(2 ** 63), "1e999", "nan")


def exit_status_bounded(args, env=None, timeout=20):
    """Runs `bioaware ARGS...`; one that is still running after `timeout` (a duration of 0:
    until a signal) gets SIGINT. Returns (exit status, stderr)."""
    import signal
    p = subprocess.Popen([BIN, *map(str, args)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=SRC,
                         env={**os.environ, **(env or {})})
    try:
        _, err = p.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        p.send_signal(signal.SIGINT)
        _, err = p.communicate(timeout=30)
    return p.returncode, err
