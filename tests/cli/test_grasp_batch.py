"""Contract of `bioaware grasp batch --requests FILE.jsonl [--threads N] --out FILE.jsonl`."""
import json
import os

from clitest import CliTestCase, run
from test_grasp import ANALYZE, OPTIMAL


def request(k):
    """ANALYZE with its synergy input varied, so that each line has its own answer."""
    r = json.loads(json.dumps(ANALYZE))
    r["input"] = [0.01 * (k + 1)]
    return r


class GraspBatchCli(CliTestCase):
    def batch(self, lines, *extra):
        d = self.tmpdir()
        req, out = os.path.join(d, "requests.jsonl"), os.path.join(d, "results.jsonl")
        with open(req, "w") as f:
            f.write("".join(l + "\n" for l in lines))
        summary = self.json_ok("grasp", "batch", "--requests", req, "--out", out, *extra, "--json")
        with open(out) as f:
            records = [json.loads(l) for l in f if l.strip()]
        return summary, records

    def test_results_in_input_order_equal_to_grasp_analyze(self):
        lines = [json.dumps(request(k)) for k in range(6)]
        summary, records = self.batch(lines, "--threads", "2")
        self.assertEqual((summary["requests"], summary["ok"], summary["errors"], summary["threads"]), (6, 6, 0, 2))
        self.assertEqual(summary["analysis"], "analyze")
        self.assertGreater(summary["requests_per_s"], 0)
        self.assertEqual([r["line"] for r in records], [1, 2, 3, 4, 5, 6])
        for k in (0, 5):  # each record is what `grasp analyze` prints for that line alone
            single = self.json_ok("grasp", "analyze", "--json", stdin=lines[k])
            self.assertTrue(records[k]["ok"])
            self.assertEqual(records[k]["result"], single)

    def test_one_thread_and_two_write_the_same_file(self):
        lines = [json.dumps(request(k)) for k in range(5)]
        _, one = self.batch(lines, "--threads", "1")
        _, two = self.batch(lines, "--threads", "2")
        self.assertEqual(one, two)

    def test_a_bad_line_is_an_error_record_naming_its_line(self):
        bad = request(1)
        bad["contacts"][1]["finger"] = "pinky"
        lines = [json.dumps(request(0)), "{not json", "", json.dumps(bad), json.dumps(request(2))]
        summary, records = self.batch(lines)
        self.assertEqual((summary["requests"], summary["ok"], summary["errors"]), (4, 2, 2))
        self.assertEqual([r["line"] for r in records], [1, 2, 4, 5])  # the blank line 3 is skipped
        self.assertEqual([r["ok"] for r in records], [True, False, False, True])
        self.assertEqual(records[1]["error"]["field"], "line 2")
        self.assertIn("invalid JSON", records[1]["error"]["message"])
        self.assertEqual(records[2]["error"]["field"], "contacts[1].finger")
        self.assertIn("pinky", records[2]["error"]["message"])
        self.assertNotIn("result", records[2])

    def test_optimal_requests(self):
        summary, records = self.batch([json.dumps(OPTIMAL)], "--analysis", "optimal")
        self.assertEqual(summary["ok"], 1)
        self.assertEqual(records[0]["result"], self.json_ok("grasp", "optimal", "--json", stdin=json.dumps(OPTIMAL)))

    def test_bad_options(self):
        d = self.tmpdir()
        req = os.path.join(d, "r.jsonl")
        with open(req, "w") as f:
            f.write(json.dumps(ANALYZE) + "\n")
        out = os.path.join(d, "o.jsonl")
        self.bad_input("grasp", "batch", "--requests", os.path.join(d, "missing.jsonl"), "--out", out, "--json",
                       mentions=("--requests", "missing.jsonl"))
        self.bad_input("grasp", "batch", "--requests", req, "--out", out, "--threads", "-2", "--json", mentions=("--threads", "-2"))
        self.bad_input("grasp", "batch", "--requests", req, "--out", out, "--analysis", "mean", "--json",
                       mentions=("--analysis", "mean"))
        self.bad_input("grasp", "batch", "--requests", req, "--out", req, "--json", mentions=("--out",))
        with open(req) as f:  # refused before anything was written: the requests are intact
            self.assertEqual(json.loads(f.read()), ANALYZE)
        self.bad_input("grasp", "batch", "--requests", req, "--out", os.path.join(d, "no", "such", "dir.jsonl"), "--json",
                       mentions=("--out",))
        rc, _, err = run("grasp", "batch", "--out", out)
        self.assertEqual(rc, 2)
        self.assertIn("--requests", err)
