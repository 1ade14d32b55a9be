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


# --- the typed contact API: Surface factories, contact(surface, force_N=, moment_Nm=), pads, split

HOOKE = {"model": "hooke", "thickness_m": 0.003, "stiffness_N_per_m": 2500.0}
ROT = np.array([[0, -1, 0], [1, 0, 0], [0, 0, 1]], dtype=float)
FACTORIES = [
    (lambda pad: ft.Surface.sphere(radius_m=0.02, center_m=[0.001, 0, 0.002], pad=pad), "sphere"),
    (lambda pad: ft.Surface.plane(normal=[0, 0, 1], offset_m=0.01, rotation=ROT, pad=pad), "plane"),
    (lambda pad: ft.Surface.cylinder(radius_m=0.01, axis=[1, 0, 0], center_m=[0, 0, 0.005], pad=pad), "cylinder"),
    (lambda pad: ft.Surface.ellipsoid(semi_axes_m=[0.010, 0.012, 0.020], axes=ROT, pad=pad), "ellipsoid"),
    (lambda pad: ft.Surface.superquadric(semi_axes_m=[0.01, 0.01, 0.02], e1=0.8, e2=0.8, pad=pad), "superquadric"),
]
PRESSES = [[0.3, -0.2, -3.0, 0.01, 0.012, 0.0002], [0.0, 0.0, -2.0, 0.002, -0.004, 0.0],
           [0, 0, 1e-4, 0, 0, 0], [0.2, 0.1, 2.5, 0, 0, 0]]


@pytest.mark.parametrize("make,kind", FACTORIES)
@pytest.mark.parametrize("pad", [None, HOOKE])
def test_contact_of_each_surface_matches_cli(make, kind, pad):
    s = make(pad)
    assert s.type == kind
    assert s.pad["model"] == ("none" if pad is None else "hooke")
    cli = run_cli("ftsense", "contact", "--json",
                  stdin=json.dumps({"surface": s.spec(), "friction_coefficient": 0.6, "wrenches": PRESSES}))
    for w, r in zip(PRESSES, cli["results"]):
        ours = ft.contact(s, force_N=w[:3], moment_Nm=w[3:], friction_coefficient=0.6)
        assert ours["status"] == r["status"] and isinstance(ours["status"], str)
        assert ours["contact"] == r["contact"]
        for key in ("normal_force_N", "tangential_force_N", "torsion_Nm", "friction_ratio", "iterations"):
            assert ours[key] == pytest.approx(r[key], abs=1e-12), key
        if r["contact"]:
            np.testing.assert_allclose(ours["point_m"], r["point_m"], atol=1e-14)
            np.testing.assert_allclose(ours["normal"], r["normal"], atol=1e-12)
            assert ours["indentation_m"] == pytest.approx(r["indentation_m"], abs=1e-15)
            assert ours["inside_friction_cone"] == r["inside_friction_cone"]
    # The batch form: (n, 3) arrays give the same results as arrays.
    W = np.array(PRESSES)
    batch = ft.contact(s, force_N=W[:, :3], moment_Nm=W[:, 3:])
    assert batch["status"] == [r["status"] for r in cli["results"]]
    for i, r in enumerate(cli["results"]):
        if r["contact"]:
            np.testing.assert_allclose(batch["point_m"][i], r["point_m"], atol=1e-14)
            assert batch["normal_force_N"][i] == pytest.approx(r["normal_force_N"], abs=1e-12)


def test_sphere_under_a_hooke_pad_is_the_smaller_sphere():
    # A contact on the sphere of radius r - f_n / k (f pressing straight in along n) is found,
    # with the indentation f_n / k, on the padded sphere of radius r.
    r, k, fn = 0.02, 2500.0, 3.0
    padded = ft.Surface.sphere(radius_m=r, pad=HOOKE)
    shrunk = ft.Surface.sphere(radius_m=r - fn / k)
    n = np.array([0.3, -0.4, 0.866])
    n /= np.linalg.norm(n)
    c = (r - fn / k) * n
    t = np.cross(n, [1, 0, 0])
    t /= np.linalg.norm(t)
    f = -fn * n + 0.5 * t
    w = ft.wrench_from_contact(shrunk, c, f, 1e-4)
    res = ft.contact(padded, force_N=w[:3], moment_Nm=w[3:])
    assert res["status"] == "ok"
    np.testing.assert_allclose(res["point_m"], c, atol=1e-13)
    assert res["indentation_m"] == pytest.approx(fn / k, abs=1e-14)
    assert res["normal_force_N"] == pytest.approx(fn, abs=1e-12)
    assert res["tangential_force_N"] == pytest.approx(0.5, abs=1e-12)
    assert res["torsion_Nm"] == pytest.approx(1e-4, abs=1e-15)


def test_typed_api_bad_inputs_name_the_field():
    with pytest.raises(ValueError, match="radius_m"):
        ft.Surface.sphere(radius_m=-1)
    with pytest.raises(ValueError, match="pad.model"):
        ft.Surface.sphere(radius_m=0.01, pad={"model": "gel"})
    with pytest.raises(ValueError, match="pad.thickness_m"):
        ft.Surface.sphere(radius_m=0.01, pad={"model": "hooke", "thickness_m": 0.05, "stiffness_N_per_m": 10})
    with pytest.raises(ValueError, match="pad.stiffness"):
        ft.Surface.sphere(radius_m=0.01, pad={"model": "hooke", "thickness_m": 0.001, "stiffness": 10})
    with pytest.raises(ValueError, match="semi_axes_m"):
        ft.Surface.ellipsoid(semi_axes_m=[0.01, 0, 0.02])
    with pytest.raises(ValueError, match="e1"):
        ft.Surface.superquadric(semi_axes_m=[0.01, 0.01, 0.01], e1=3, e2=1)
    with pytest.raises(ValueError, match="rotation"):
        ft.Surface.plane(normal=[0, 0, 1], offset_m=0, rotation=np.diag([1.0, 1.0, -1.0]))
    s = ft.Surface.sphere(radius_m=0.01)
    with pytest.raises(ValueError, match="force_N"):
        ft.contact(s, force_N=[0, 0], moment_Nm=[0, 0, 0])
    with pytest.raises(ValueError, match="moment_Nm"):
        ft.contact(s, force_N=[0, 0, -1], moment_Nm=[0, np.nan, 0])
    with pytest.raises(ValueError, match="friction_coefficient"):
        ft.contact(s, force_N=[0, 0, -1], moment_Nm=[0, 0, 0], friction_coefficient=-0.5)
    assert ft.STATUS_NAMES[0] == "ok" and "not_pressing" in ft.STATUS_NAMES


def test_ati_evaluation_matches_cli(tmp_path):
    cal_path = os.path.join(os.path.dirname(__file__), "..", "..", "tests", "ftsense", "data", "ati_nano17_FT8577.cal")
    cal = ft.load_ati_calibration(cal_path)
    rng = np.random.default_rng(3)
    volts = 0.05 * rng.normal(size=(12, cal.gauges))
    gauges = tmp_path / "g.csv"
    with open(gauges, "w") as f:
        f.write(",".join(f"g{i + 1}_V" for i in range(cal.gauges)) + "\n")
        for row in volts:
            f.write(",".join(repr(float(v)) for v in row) + "\n")
    cli = run_cli("ftsense", "evaluate", "--calibration", cal_path, "--gauges", str(gauges), "--bias-samples", "3",
                  "--json")
    ours = ft.evaluate_ati(cal, ft.read_gauge_voltages(str(gauges), cal.gauges), bias_samples=3)
    np.testing.assert_allclose(ours["wrenches"], cli["wrenches"], rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(ours["bias_V"], cli["bias_V"], atol=1e-15)
    assert ours["over_range"] == cli["over_range"] and ours["columns"] == cli["columns"]
    assert cal.info()["serial"] == cli["calibration"]["serial"]
    # W = matrix (v - bias), by NumPy.
    np.testing.assert_allclose(ours["wrenches"], (volts - volts[:3].mean(axis=0)) @ cal.matrix.T, atol=1e-9)
    with pytest.raises(ValueError, match="bias_samples"):
        ft.evaluate_ati(cal, volts, bias_samples=13)


def test_evaluate_and_rig_match_cli(tmp_path):
    data_csv, cal_yaml = str(tmp_path / "d.csv"), str(tmp_path / "c.yaml")
    run_cli("ftsense", "rig", "--out", data_csv, "--per-set", "15", "--seed", "5", "--json")
    cli = run_cli("ftsense", "calibrate", "--method", "global", "--data", data_csv, "--out", cal_yaml, "--json")
    ev_cli = run_cli("ftsense", "evaluate", "--calibration", cal_yaml, "--data", data_csv, "--json")
    model = ft.load_sensor_model()
    ours = ft.simulate_rig(model, [[1], [2], [3], [4], [5], [6]], per_set=15, load_fraction=0.8, seed=5)
    data = ft.read_dataset(data_csv)
    np.testing.assert_allclose(ours.W, data.W, rtol=1e-12, atol=1e-12)  # the CSV round-trips the rig's numbers
    ev = ft.evaluate(ft.load_calibration(cal_yaml), data)
    assert ev["overall_rms_percent_fs"] == pytest.approx(ev_cli["overall_rms_percent_fs"], rel=1e-9)
    assert cli["method"] == "global"
    with pytest.raises(ValueError, match="per_set"):
        ft.simulate_rig(model, [[1]], per_set=2_000_000_000)
