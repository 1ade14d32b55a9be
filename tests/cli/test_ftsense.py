"""Contract of `bioaware ftsense contact|calibrate|evaluate|stream`."""
import csv
import json
import math
import os

from clitest import CliTestCase, run

ISSUE_ELLIPSOID = {"type": "ellipsoid", "A": [[1.0, 0, 0], [0, 10.0 / 12, 0], [0, 0, 0.5]], "R": 0.010}


class FtsenseContactCli(CliTestCase):
    def contact(self, request):
        return self.json_ok("ftsense", "contact", "--json", stdin=json.dumps(request))

    def test_issue_vector_and_degenerate(self):
        obj = self.contact({"surface": ISSUE_ELLIPSOID,
                            "wrenches": [[1, 0.5, -5, -0.01, 0.02, 0.002], [0, 0, 1e-4, 0, 0, 0],
                                         [0, 0, -2, 0, 0.1, 0]]})
        r = obj["results"]
        self.assertEqual(len(r), 3)
        self.assertTrue(r[0]["contact"])
        for a, b in zip(r[0]["point_m"], [0, 0, 0.020]):
            self.assertAlmostEqual(a, b, places=12)
        self.assertAlmostEqual(r[0]["normal_torque_Nm"], 0.002, places=12)
        self.assertEqual(r[0]["force_N"], [1, 0.5, -5])
        self.assertLessEqual({"contact", "point_m", "force_N", "normal_torque_Nm", "normal"}, set(r[0]))
        self.assertFalse(r[1]["contact"])
        self.assertIn("threshold", r[1]["reason"])
        self.assertFalse(r[2]["contact"])  # axis 50 mm away, f.m = 0
        self.assertIn("axis", r[2]["reason"])

    def test_every_surface_type_with_pose(self):
        rot = [[0, -1, 0], [1, 0, 0], [0, 0, 1]]
        specs = [
            {"type": "sphere", "radius_m": 0.02, "center_m": [0.01, 0, 0]},
            {"type": "cylinder", "radius_m": 0.01, "axis": [1, 0, 0], "center_m": [0, 0, 0.005]},
            {"type": "plane", "normal": [0, 0, 1], "offset_m": 0.01, "rotation": rot},
            {"type": "superquadric", "semi_axes_m": [0.01, 0.01, 0.02], "e1": 0.8, "e2": 0.8},
            dict(ISSUE_ELLIPSOID, center_m=[0, 0, 0.001], rotation=rot),
        ]
        for spec in specs:
            # a press straight down through the surface's centre: the top of each of them
            cx, cy, _ = spec.get("center_m", [0, 0, 0])
            obj = self.contact({"surface": spec, "wrenches": [[0, 0, -3, -3 * cy, 3 * cx, 0]]})
            r = obj["results"][0]
            self.assertTrue(r["contact"], spec)
            self.assertAlmostEqual(r["point_m"][0], spec.get("center_m", [0, 0, 0])[0], places=9)
            self.assertGreater(r["point_m"][2], 0)
            self.assertAlmostEqual(r["normal"][2], 1.0, places=9)

    def test_bad_requests_name_the_field(self):
        self.bad_input("ftsense", "contact", "--json", stdin="{", mentions=("stdin", "invalid JSON"))
        self.bad_input("ftsense", "contact", "--json", stdin=json.dumps({"wrenches": []}),
                       mentions=("surface", "missing"))
        self.bad_input("ftsense", "contact", "--json",
                       stdin=json.dumps({"surface": {"type": "sphere", "radius_m": -1}, "wrenches": []}),
                       mentions=("surface.radius_m", "-1"))
        self.bad_input("ftsense", "contact", "--json",
                       stdin=json.dumps({"surface": {"type": "torus"}, "wrenches": []}),
                       mentions=("surface.type", "torus"))
        self.bad_input("ftsense", "contact", "--json",
                       stdin=json.dumps({"surface": {"type": "sphere", "radius_m": 0.01},
                                         "wrenches": [[0, 0, -1, 0, 0, 0], [1, 2, 3]]}),
                       mentions=("wrenches[1]", "6"))
        self.bad_input("ftsense", "contact", "--json",
                       stdin=json.dumps({"surface": {"type": "ellipsoid", "A": [[1, 0, 0], [0, 1, 0], [0, 0, 0]],
                                                     "R": 0.01}, "wrenches": []}),
                       mentions=("surface.A", "invertible"))
        self.bad_input("ftsense", "contact", "--json",
                       stdin=json.dumps({"surface": {"type": "plane", "normal": [0, 0, 1], "offset_m": 0,
                                                     "rotation": [[2, 0, 0], [0, 1, 0], [0, 0, 1]]},
                                         "wrenches": []}),
                       mentions=("surface.rotation",))


class FtsenseCalibrationCli(CliTestCase):
    def rig(self, out, *args):
        return self.json_ok("ftsense", "rig", "--out", out, *args, "--json")

    def test_calibrate_evaluate_global_and_face_by_face(self):
        d = self.tmpdir()
        data, pairs = os.path.join(d, "global.csv"), os.path.join(d, "pairs.csv")
        self.assertEqual(self.rig(data, "--per-set", "20")["samples"], 120)
        with open(data) as f:
            header = next(csv.reader(f))
        self.assertEqual(header[0], "loaded_face")
        self.assertEqual(header[1:7], ["f1_fx_N", "f1_fy_N", "f1_fz_N", "f1_tx_Nm", "f1_ty_Nm", "f1_tz_Nm"])
        self.assertEqual(header[-1], "g36")
        cal_path = os.path.join(d, "cal.yaml")
        obj = self.json_ok("ftsense", "calibrate", "--method", "global", "--data", data, "--out", cal_path, "--json")
        self.assertEqual(obj["method"], "global")
        self.assertEqual(len(obj["matrix"]), 36)
        self.assertTrue(all(len(r) == 36 for r in obj["matrix"]))
        self.assertLess(obj["fit_rms_percent_fs"], 1.0)
        self.rig(pairs, "--loadings", "1+3,2+4,5+2,5+3,5+4", "--per-set", "10", "--seed", "7",
                 "--load-fraction", "0.5")
        ev = self.json_ok("ftsense", "evaluate", "--calibration", cal_path, "--data", pairs, "--json")
        self.assertEqual(len(ev["faces"]), 6)
        self.assertEqual(set(ev["faces"][0]["rms_percent_fs"]), {"fx", "fy", "fz", "tx", "ty", "tz"})
        self.assertLess(ev["overall_rms_percent_fs"], 1.0)

        # face by face: faces 1-5 on flange 1 at face 6, then face 6 with the flange on face 1
        fbf_a, fbf_b = os.path.join(d, "fbf_a.csv"), os.path.join(d, "fbf_b.csv")
        self.rig(fbf_a, "--loadings", "1,2,3,4,5", "--flange", "frame", "--per-set", "20")
        self.rig(fbf_b, "--loadings", "6", "--flange", "frame", "--flange-face", "1", "--per-set", "20")
        fbf = os.path.join(d, "fbf.csv")
        with open(fbf, "w") as out, open(fbf_a) as a, open(fbf_b) as b:
            out.write(a.read())
            out.write("".join(b.readlines()[1:]))
        obj = self.json_ok("ftsense", "calibrate", "--method", "face-by-face", "--data", fbf, "--out", cal_path,
                           "--json")
        m = obj["matrix"]
        self.assertEqual(m[0][6], 0.0)  # block diagonal
        self.assertNotEqual(m[0][0], 0.0)
        pairs_frame = os.path.join(d, "pairs_frame.csv")
        self.rig(pairs_frame, "--loadings", "1+3,2+4,5+2,5+3,5+4", "--flange", "frame", "--per-set", "10",
                 "--load-fraction", "0.5")
        ev_fbf = self.json_ok("ftsense", "evaluate", "--calibration", cal_path, "--data", pairs_frame, "--json")
        self.assertGreater(ev_fbf["overall_rms_percent_fs"], 5 * ev["overall_rms_percent_fs"])

        quasi = os.path.join(d, "quasi.csv")
        self.rig(quasi, "--loadings", "1,2,3,4,5", "--flange", "frame", "--per-set", "20")
        obj = self.json_ok("ftsense", "calibrate", "--method", "quasi-global", "--data", quasi, "--json")
        self.assertTrue(all(v == 0.0 for row in obj["matrix"][30:] for v in row))
        self.assertTrue(obj["diagnostics"]["notes"])

    def test_bad_datasets_and_options(self):
        d = self.tmpdir()
        data = os.path.join(d, "no3.csv")
        self.rig(data, "--loadings", "1,2,4,5,6", "--per-set", "20")
        self.bad_input("ftsense", "calibrate", "--method", "global", "--data", data, "--json",
                       mentions=("face 3", "never loaded"))
        self.bad_input("ftsense", "calibrate", "--method", "total", "--data", data, "--json",
                       mentions=("--method", "total"))
        self.bad_input("ftsense", "calibrate", "--method", "global", "--data", os.path.join(d, "none.csv"),
                       "--json", mentions=("none.csv",))
        bad = os.path.join(d, "bad.csv")
        with open(data) as f:
            lines = f.readlines()
        cells = lines[3].split(",")
        cells[5] = "abc"
        lines[3] = ",".join(cells)
        with open(bad, "w") as f:
            f.writelines(lines)
        self.bad_input("ftsense", "calibrate", "--method", "global", "--data", bad, "--json",
                       mentions=("bad.csv:4", "f1_ty_Nm", "abc"))
        self.bad_input("ftsense", "rig", "--out", data, "--loadings", "1,6", "--flange", "frame", "--json",
                       mentions=("--loadings", "face 6"))
        self.bad_input("ftsense", "rig", "--out", data, "--loadings", "1,9", "--json", mentions=("--loadings",))
        self.bad_input("ftsense", "evaluate", "--calibration", os.path.join(d, "missing.yaml"), "--data", data,
                       "--json", mentions=("missing.yaml",))


class FakeNetFt:
    """A bounded fake Net F/T on loopback: answers one start request with `n` records, then exits."""

    def __init__(self, n, wrench=(0.3, -0.2, -2.5, 0.0, 0.0, 0.0), cpf=1e6, cpt=1e6, drop=()):
        import socket
        import threading
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.bind(("127.0.0.1", 0))
        self.sock.settimeout(10.0)
        self.port = self.sock.getsockname()[1]
        self.n, self.wrench, self.cpf, self.cpt, self.drop = n, wrench, cpf, cpt, set(drop)
        self.commands = []
        self.thread = threading.Thread(target=self.serve, daemon=True)
        self.thread.start()

    def serve(self):
        import struct
        import time
        try:
            while True:
                data, addr = self.sock.recvfrom(64)
                header, cmd, count = struct.unpack(">HHI", data)
                self.commands.append(cmd)
                if header == 0x1234 and cmd in (2, 3):
                    break
            counts = [round(v * (self.cpf if i < 3 else self.cpt)) for i, v in enumerate(self.wrench)]
            for k in range(1, self.n + 1):
                if k not in self.drop:
                    self.sock.sendto(struct.pack(">III6i", k, k, 0, *counts), addr)
                time.sleep(0.001)
        except OSError:
            pass
        finally:
            self.sock.close()

    def join(self):
        self.thread.join(timeout=10.0)


class FtsenseStreamCli(CliTestCase):
    def test_simulated_stream_is_bounded(self):
        obj = self.json_ok("ftsense", "stream", "--samples", "30", "--json")
        self.assertEqual(obj["samples"], 30)
        self.assertEqual(len(obj["results"]), 30)
        self.assertGreater(obj["contacts"], 10)
        hits = [r for r in obj["results"] if r["contact"]]
        self.assertTrue(all(abs(r["point_m"][2] - 0.010) < 1e-9 for r in hits))
        self.assertTrue(any(not r["contact"] for r in obj["results"]))  # the releases
        obj = self.json_ok("ftsense", "stream", "--samples", "100000", "--duration", "0.2", "--json")
        self.assertEqual(obj["ended_by"], "duration")
        self.assertLess(obj["samples"], 100000)

    def test_netft_stream_from_fake_server(self):
        server = FakeNetFt(20, cpf=1e6, cpt=1e6, drop=(5,))
        # the press: 2.5 N down at (5, 0) mm on a plane 10 mm up
        fx, fy, fz = 0.3, -0.2, -2.5
        c = (0.005, 0.0, 0.010)
        m = (c[1] * fz - c[2] * fy, c[2] * fx - c[0] * fz, c[0] * fy - c[1] * fx)
        server.wrench = (fx, fy, fz, *m)
        spec = json.dumps({"type": "plane", "normal": [0, 0, 1], "offset_m": 0.010})
        obj = self.json_ok("ftsense", "stream", "--netft", f"127.0.0.1:{server.port}", "--surface", spec,
                           "--samples", "19", "--timeout", "2", "--json")
        server.join()
        self.assertEqual(obj["samples"], 19)
        self.assertEqual(obj["stats"]["lost"], 1)
        self.assertEqual(obj["contacts"], 19)
        for r in obj["results"]:
            for a, b in zip(r["point_m"], c):
                self.assertAlmostEqual(a, b, places=5)
        self.assertIn(2, server.commands)

    def test_stream_bad_input(self):
        self.bad_input("ftsense", "stream", "--netft", "127.0.0.1:70000", "--surface",
                       '{"type":"sphere","radius_m":0.01}', "--json",
                       mentions=("--netft", "70000"))
        self.bad_input("ftsense", "stream", "--netft", "127.0.0.1:9", "--json", mentions=("--surface", "required"))
        self.bad_input("ftsense", "stream", "--samples", "0", "--json", mentions=("--samples",))
        self.bad_input("ftsense", "stream", "--surface", '{"type":"sphere"}', "--json",
                       mentions=("surface.radius_m", "missing"))
        server = FakeNetFt(0)  # never answers with data
        spec = json.dumps({"type": "sphere", "radius_m": 0.01})
        self.bad_input("ftsense", "stream", "--netft", f"127.0.0.1:{server.port}", "--surface", spec,
                       "--timeout", "0.2", "--json", mentions=("no data",))
        server.join()


class FtsenseReproduceCli(CliTestCase):
    def test_section_keys_and_figures(self):
        out_dir = self.tmpdir()
        obj = self.json_ok("reproduce", "ftsense", "--quick", "--out", out_dir, "--json", timeout=300)
        ft = obj["ftsense"]
        self.assertEqual(set(ft), {"calibration", "contact_fig6_21", "contact_patches_fig6_2", "noise_sensitivity",
                                   "issue_test_vector"})
        self.assertLess(ft["issue_test_vector"]["error_m"], 1e-12)
        cal = ft["calibration"]
        self.assertGreater(cal["face_by_face"]["two_faces_rms_percent_fs"],
                           5 * cal["global"]["two_faces_rms_percent_fs"])
        figs = {f["id"]: f for f in obj["figures"]}
        self.assertEqual(figs["fig6.21b"]["thesis"], 3.0)
        self.assertLess(figs["fig6.21b"]["ours"], 1.0)
        self.assertEqual(len(ft["contact_fig6_21"]["points_mm"]), 9)
        for shape in ("cube", "sphere", "ellipsoid"):
            self.assertEqual(ft["contact_patches_fig6_2"][shape]["missed"], 0)
            self.assertLess(ft["contact_patches_fig6_2"][shape]["mean_error_mm"], 1.0)
        for png in ("fig6_21.png", "fig6_7_vs_6_16.png", "ftsense_noise.png"):
            self.assertTrue(os.path.exists(os.path.join(out_dir, png)), png)
