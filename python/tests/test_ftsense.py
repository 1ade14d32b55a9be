"""bioaware.ftsense against `ftsense contact|rig|calibrate` (C++) and the NumPy closed form."""
import json
import os
import sys

import numpy as np
import pytest

import bioaware.ftsense as ft
from conftest import run_cli

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "bench"))
from python_contact import ellipsoid_of, numpy_contact, random_wrenches  # noqa: E402

ISSUE_ELLIPSOID = {"type": "ellipsoid", "A": [[1.0, 0, 0], [0, 10.0 / 12, 0], [0, 0, 0.5]], "R": 0.010}
WRENCHES = [[1, 0.5, -5, -0.01, 0.02, 0.002], [0, 0, 1e-4, 0, 0, 0], [0, 0, -2, 0, 0.1, 0]]


def test_single_and_batch_match_cli():
    cli = run_cli("ftsense", "contact", "--json", stdin=json.dumps({"surface": ISSUE_ELLIPSOID, "wrenches": WRENCHES}))
    s = ft.Surface(ISSUE_ELLIPSOID)
    batch = ft.detect_contact(s, np.array(WRENCHES))
    for i, r in enumerate(cli["results"]):
        single = ft.detect_contact(s, WRENCHES[i])
        assert single["contact"] == r["contact"] == bool(batch["contact"][i])
        if r["contact"]:
            np.testing.assert_allclose(single["point_m"], r["point_m"], atol=1e-15)
            np.testing.assert_allclose(batch["point_m"][i], r["point_m"], atol=1e-15)
            assert batch["normal_torque_Nm"][i] == pytest.approx(r["normal_torque_Nm"], abs=1e-15)
        else:
            assert single["reason"] == r["reason"]
            assert ft.STATUS_NAMES[batch["status"][i]] == single["status"]
            assert np.isnan(batch["point_m"][i]).all()
    np.testing.assert_allclose(batch["point_m"][0], [0, 0, 0.020], atol=1e-12)


@pytest.mark.parametrize("spec", [ISSUE_ELLIPSOID,
                                  dict(ISSUE_ELLIPSOID, center_m=[0, 0.001, 0.002], rotation=[[0, -1, 0], [1, 0, 0], [0, 0, 1]]),
                                  {"type": "sphere", "radius_m": 0.02, "center_m": [0.01, 0, 0]}])
def test_batch_matches_numpy_closed_form_and_recovers_contacts(spec):
    s = ft.Surface(spec)
    rng = np.random.default_rng(5)
    W, c, K = random_wrenches(s, 500, rng)
    ours = ft.detect_contact(s, W)
    point, normal, K_np, ok = numpy_contact(*ellipsoid_of(s), W)
    assert ours["contact"].all() and ok.all()
    np.testing.assert_allclose(ours["point_m"], point, atol=1e-12)
    np.testing.assert_allclose(ours["normal"], normal, atol=1e-10)
    np.testing.assert_allclose(ours["normal_torque_Nm"], K_np, atol=1e-12)
    np.testing.assert_allclose(ours["point_m"], c, atol=1e-11)
    np.testing.assert_allclose(ours["normal_torque_Nm"], K, atol=1e-12)
    # wrench_from_contact is the inverse map.
    np.testing.assert_allclose(ft.wrench_from_contact(s, c[0], W[0, :3], K[0]), W[0], atol=1e-14)


def test_other_surfaces_and_iterative():
    plane = ft.Surface({"type": "plane", "normal": [0, 0, 1], "offset_m": 0.01})
    c, f = np.array([0.003, -0.002, 0.01]), np.array([0.2, 0.1, -3.0])
    w = ft.wrench_from_contact(plane, c, f, 1e-4)
    r = ft.detect_contact(plane, w)
    np.testing.assert_allclose(r["point_m"], c, atol=1e-12)
    quad = ft.Surface({"type": "superquadric", "semi_axes_m": [0.01, 0.01, 0.02], "e1": 0.8, "e2": 0.8})
    it = ft.detect_contact(ft.Surface(ISSUE_ELLIPSOID), WRENCHES[0], iterative=True)
    np.testing.assert_allclose(it["point_m"], [0, 0, 0.02], atol=1e-9)
    assert it["iterations"] > 0
    assert ft.detect_contact(quad, [0, 0, -1, 0, 0, 0])["contact"]


def test_calibration_matches_cli(tmp_path):
    data_csv, cal_yaml = str(tmp_path / "global.csv"), str(tmp_path / "cal.yaml")
    run_cli("ftsense", "rig", "--out", data_csv, "--per-set", "20", "--json")
    cli = run_cli("ftsense", "calibrate", "--method", "global", "--data", data_csv, "--out", cal_yaml, "--json")
    model = ft.load_sensor_model()
    data = ft.read_dataset(data_csv)
    assert len(data) == 120 and data.W.shape == (36, 120)
    cal = ft.calibrate(data, "global", full_scale=model.full_scale)
    np.testing.assert_allclose(cal.C, cli["matrix"], rtol=1e-9, atol=1e-12)
    assert cal.fit_rms_percent_fs == pytest.approx(cli["fit_rms_percent_fs"], rel=1e-9)
    loaded = ft.load_calibration(cal_yaml)
    np.testing.assert_allclose(loaded.C, cal.C, rtol=1e-9, atol=1e-12)
    # W_est = C s + b, one sample and the batch form, against NumPy.
    S = data.S.T
    np.testing.assert_allclose(ft.estimate_wrenches(cal, S), S @ cal.C.T + cal.bias, atol=1e-9)
    np.testing.assert_allclose(ft.estimate_wrenches(cal, S[0]), cal.C @ S[0] + cal.bias, atol=1e-9)
    ev = ft.evaluate(cal, data, faces=[1, 2, 3, 4, 5])
    assert ev["rms_percent_fs"].shape == (6, 6) and ev["overall_rms_percent_fs"] < 1.0


def test_simulated_rig_and_face_by_face():
    model = ft.load_sensor_model()
    data = ft.simulate_rig(model, [[1], [2], [3], [4], [5], [6]], per_set=15, flange="face", seed=3)
    cal = ft.calibrate(data, "face-by-face", full_scale=model.full_scale)
    assert cal.method == "face-by-face"
    off = cal.C.copy()
    for k in range(6):
        off[6 * k:6 * k + 6, 6 * k:6 * k + 6] = 0
    assert np.abs(off).max() == 0  # block diagonal (6.1)-(6.3)
    s = ft.gauge_readings(model, np.zeros(36))
    np.testing.assert_allclose(s, model.offset)


def test_bad_inputs(tmp_path):
    s = ft.Surface(ISSUE_ELLIPSOID)
    with pytest.raises(ValueError, match="wrenches"):
        ft.detect_contact(s, np.zeros((4, 5)))
    with pytest.raises(ValueError, match=r"wrenches\[1\]\[2\]"):
        ft.detect_contact(s, [[0, 0, -1, 0, 0, 0], [0, 0, np.nan, 0, 0, 0]])
    with pytest.raises(ValueError, match="wrenches"):
        ft.detect_contact(s, np.array(["x"] * 6))
    with pytest.raises(ValueError, match="spec.R"):
        ft.Surface({"type": "ellipsoid", "A": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "R": -1})
    with pytest.raises(ValueError, match="spec"):
        ft.Surface({"type": "torus"})
    with pytest.raises(ValueError, match="min_force_N"):
        ft.detect_contact(s, WRENCHES[0], min_force_N=float("nan"))
    with pytest.raises(ValueError, match="c_m"):
        ft.surface_normal(s, [0, 0])
    with pytest.raises(ValueError, match="face"):
        ft.patch_surface(ft.load_sensor_model(), 7)
    with pytest.raises(ValueError, match="method"):
        ft.calibrate(ft.simulate_rig(ft.load_sensor_model(), [[1]], 2), "best", full_scale=np.ones(6))
    with pytest.raises(ValueError, match="missing.csv"):
        ft.read_dataset(str(tmp_path / "missing.csv"))
