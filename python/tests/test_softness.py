"""bioaware.softness against the CLI (C++), NumPy pixel counts, and the closed forms of ch. 4-5."""
import numpy as np
import pytest

import bioaware.softness as soft
from conftest import run_cli


@pytest.fixture(scope="module")
def frame():
    return soft.synthetic_frame(area_mm2=150.0, seed=4)


def test_thesis_segmentation_matches_numpy(frame):
    assert frame.dtype == np.uint8 and frame.shape == (240, 320, 3)
    r = soft.segment_thesis(frame, 120, 1200.0)
    n = int((frame[:, :, 2] > 120).sum())  # (4.1): red channel (BGR index 2) above T
    assert r["pixels"] == n
    assert r["area_mm2"] == pytest.approx(n * 1200.0 / (320 * 240))
    assert soft.segment_thesis_naive(frame, 120, 1200.0) == r
    red = np.ascontiguousarray(frame[:, :, 2])
    assert soft.segment_thesis(red, 120, 1200.0)["pixels"] == n  # H x W is taken as the red channel
    # A non-contiguous view is accepted too (copied once).
    assert soft.segment_thesis(frame[:, :, 2], 120, 1200.0)["pixels"] == n


def test_automatic_segmentation_recovers_the_area(frame):
    seg = soft.AutoSegmenter()
    seg.set_background(soft.synthetic_frame(area_mm2=150.0, seed=5, background=True))
    r = seg.segment(frame, 1200.0)
    assert r["found"]
    assert r["area_mm2"] == pytest.approx(150.0, rel=0.03)
    mask = seg.last_mask
    assert mask.dtype == np.uint8 and mask.shape == frame.shape[:2]


def test_fyd_functions_against_closed_forms():
    fyd = soft.default_fyd_model()
    specimens = fyd.specimens
    assert len(specimens) == 5
    crowns = soft.initialization_crown(fyd, [s["stiffness_N_per_m"] for s in specimens])
    np.testing.assert_allclose(crowns, [s["crown_m"] for s in specimens], atol=1.5e-3)
    P = crowns[2]
    F1, F2 = soft.fyd_force_from_depth(fyd, P, [1e-3, 2e-3])
    assert F2 == pytest.approx(2 * F1)  # F = k(P) delta
    k = F1 / 1e-3
    assert soft.fyd_force_from_area(fyd, P, 1e-5) == pytest.approx(k / (2 * np.pi * fyd.indenter_radius_m) * 1e-5)
    cone = soft.indentation_cone(0.03, 1e-4, 0.004)  # (4.2)-(4.6)
    r = np.sqrt(1e-4 / np.pi)
    assert cone["r_m"] == pytest.approx(r) and cone["h_m"] == pytest.approx(0.03 * 0.004 / (0.03 - r))
    v, t = soft.indentation_mesh(0.03, 1e-4, 0.004, segments=12, rings=3)
    assert v.shape[1] == 3 and t.shape[1] == 3 and t.max() < len(v)
    crown = soft.simulate_crown(fyd, P, 8.0)
    assert abs(crown["position_m"][-1] - P) < 0.5e-3


def test_fyd2_contact_model_closed_forms():
    m = soft.default_fyd2_model()
    lam = m.lambda_at(0.5)
    assert soft.indentation_from_force(2.0, lam) == pytest.approx(np.sqrt(2.0 / lam))  # (5.3)
    assert soft.stiffness_at(lam, 0.004) == pytest.approx(2 * lam * 0.004)  # (5.1)
    d = np.linspace(0.001, 0.012, 12)
    Rf, l = m.finger_radius_m, m.half_length_m
    phi = soft.contact_angle(d, Rf, l)
    np.testing.assert_allclose(soft.model_contact_area(d, Rf, l), np.pi * (Rf * np.sin(phi)) ** 2)  # (5.5)
    np.testing.assert_allclose(soft.contact_angle_tangent_formula(d, Rf, l), phi, atol=1e-9)
    np.testing.assert_allclose(soft.fabric_angle(d, l), np.arctan(d / l))  # (5.4)


def test_session_matches_cli():
    m = soft.default_fyd2_model()
    cli = run_cli("softness", "track", "--mode", "stiffness", "--controller", "improved", "--duration-s", 3,
                  "--no-render", "--json")
    r = soft.run_session(m, "stiffness", improved=True, duration_s=3.0, render_frames=False)
    assert r["stiffness_rmse_N_per_mm"] == pytest.approx(cli["rmse_N_per_mm"], rel=1e-12)
    assert r["stiffness_samples"] == cli["samples"] and r["safety"] == cli["safety"] == "ok"
    assert len(r["log"]["t_s"]) > 100


def test_controllers_take_their_law_from_the_model():
    m = soft.default_fyd2_model()
    c = m.controllers
    assert c["thesis_stiffness"]["P"] == 1.0 and c["thesis_stiffness"]["I"] == 0.01
    assert c["thesis_stiffness"]["error_unit"] == "N_per_mm" and c["thesis_fa"]["error_unit"] == "relative"
    assert c["improved"]["lead_s"] == 0.0175 and c["improved"]["trim_gain_per_s"] == 1.0
    # One incremental thesis step from 30 deg with nothing touching (e = 1 N/mm): P + I degrees.
    ctrl = soft.ThesisStiffnessController(m, 1000.0)
    assert ctrl.period_s == pytest.approx(1.0 / c["thesis_stiffness"]["rate_hz"])
    r = soft.Fyd2Reading()
    r.t_s, r.stretch_measured_rad, r.force_fresh, r.force_N = 0.01, np.radians(30.0), True, 0.0
    assert np.degrees(ctrl.step(r)) - 30.0 == pytest.approx(1.0 + 0.01)
    with pytest.raises(TypeError):
        soft.ImprovedStiffnessController(m, 1000.0, 0.03, 2.0)  # no gain arguments: the model holds them


def test_bad_inputs(frame):
    with pytest.raises(ValueError, match="uint8"):
        soft.segment_thesis(frame.astype(np.float64), 120, 1200.0)
    with pytest.raises(ValueError, match="shape"):
        soft.segment_thesis(np.zeros((4, 4, 4), np.uint8), 120, 1200.0)
    with pytest.raises(ValueError, match="threshold"):
        soft.segment_thesis(frame, float("nan"), 1200.0)
    with pytest.raises(ValueError, match="frame_area_mm2"):
        soft.segment_thesis(frame, 100, -1.0)
    with pytest.raises(ValueError, match="image"):
        soft.segment_thesis("frame.png", 100, 1.0)
    with pytest.raises(ValueError, match="blur_kernel_px"):
        soft.AutoSegmenter(blur_kernel_px=4)
    with pytest.raises(ValueError, match="mode"):
        soft.run_session(soft.default_fyd2_model(), "pressure")  # the runtime's session, under its old name
    with pytest.raises(ValueError, match="duration"):
        soft.run_session(soft.default_fyd2_model(), "stiffness", duration_s=-1.0)
    with pytest.raises(ValueError, match="nope.yaml"):
        soft.load_fyd2_model("/nonexistent/nope.yaml")
    with pytest.raises(ValueError, match="indentation"):
        soft.indentation_cone(0.03, 1e-4, float("nan"))


def test_area_synth_init_match_cli(tmp_path):
    """`area`, `synth`, `initialize_fyd` against `softness area|synth|init --json` on the same input."""
    img, bg = str(tmp_path / "f.png"), str(tmp_path / "bg.png")
    cli = run_cli("softness", "synth", "--out", img, "--background-out", bg, "--area-mm2", 150, "--seed", 4, "--json")
    ours = soft.synth(str(tmp_path / "g.png"), background_out=str(tmp_path / "h.png"), area_mm2=150.0, seed=4)
    assert {k: v for k, v in ours.items() if k != "out"} == {k: v for k, v in cli.items() if k != "out"}
    np.testing.assert_array_equal(soft.read_frame(img), soft.read_frame(str(tmp_path / "g.png")))
    for extra, kw in (((), {}), (("--threshold", 115), {"threshold": 115}), (("--crown-mm", 15), {"crown_mm": 15.0}),
                      (("--background", bg), {"background": bg}), (("--crown-mm", 99, "--clamp"), {"crown_mm": 99.0, "clamp": True})):
        cli = run_cli("softness", "area", "--image", img, "--frame-area-mm2", 1200, *extra, "--json")
        assert soft.area(img, 1200.0, **kw) == cli, extra
        assert soft.area(soft.read_frame(img), 1200.0, **kw) == cli, extra  # the array, not the file
    with pytest.raises(ValueError, match="crown_mm"):
        soft.area(img, 1200.0, crown_mm=99.0)
    for k, extra in ((0.118, ()), (0.5, ("--clamp",))):
        cli = run_cli("softness", "init", "--stiffness-N-per-mm", k, *extra, "--json")
        assert soft.initialize_fyd("fyd", k, clamp=bool(extra)) == cli
    with pytest.raises(ValueError, match="stiffness_N_per_mm"):
        soft.initialize_fyd(soft.default_fyd_model(), 0.5)


def test_synth_refusals():
    with pytest.raises(ValueError, match="512 MiB"):
        soft.synthetic_frame(width=200000, height=200000)
    with pytest.raises(ValueError, match="clipped"):
        soft.synthetic_frame(area_mm2=5000.0, frame_area_mm2=1200.0)
    with pytest.raises(ValueError, match="no image format"):
        soft.synth("/tmp/bioaware_never.txt")
    with pytest.raises(ValueError, match="is a directory"):
        soft.read_frame("/tmp")


def test_capture_track_search_match_cli(tmp_path):
    for i, a in enumerate((0, 80, 160)):
        soft.synth(str(tmp_path / ("f_%03d.png" % i)), area_mm2=a, seed=i + 1)
    pattern = str(tmp_path / "f_%03d.png")
    cli = run_cli("softness", "capture", "--source", pattern, "--frame-area-mm2", 1200, "--json")
    ours = soft.capture(pattern, 1200.0)
    assert ours["area_mm2"] == cli["area_mm2"] and ours["frames"] == cli["frames"] == 3
    assert set(ours) == set(cli)
    cli = run_cli("softness", "track", "--mode", "fa", "--specimen", 2, "--duration-s", 2, "--no-render", "--json")
    ours = soft.track("fyd2", mode="fa", specimen=2, duration_s=2.0, render_frames=False)
    log = ours.pop("log")
    assert ours == cli
    assert len(log["t_s"]) > 10 and set(log) == {"t_s", "depth_mm", "force_N", "stretch_deg", "stiffness_N_per_mm"}
    cli = run_cli("softness", "track", "--mode", "stiffness", "--reference", 100, "--clamp", "--duration-s", 1,
                  "--no-render", "--json")
    ours = soft.track(mode="stiffness", reference_SI=100e3, clamp=True, duration_s=1.0, render_frames=False)
    ours.pop("log")
    assert ours == cli
    cli = run_cli("softness", "search-regime", "--camera-sweep", "--duration-s", 1, "--no-render", "--json")
    assert soft.search_regime(duration_s=1.0, sweep="camera", render_frames=False) == cli
    with pytest.raises(ValueError, match="sweep"):
        soft.search_regime(sweep="magic")
