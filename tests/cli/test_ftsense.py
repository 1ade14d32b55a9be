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
        self.assertEqual(set(r[0]), {"contact", "point_m", "force_N", "normal_torque_Nm", "normal"})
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
