"""bioaware.kinematics against the CLI (C++) and an independent NumPy DH chain."""
import numpy as np
import pytest

import bioaware.kinematics as kin
from conftest import HAND, model_path, run_cli


def dh(a, alpha, d, theta):
    """T = Rz(theta) Tz(d) Tx(a) Rx(alpha), the standard DH row of tables 1.1-1.5."""
    ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
    return np.array([[ct, -st * ca, st * sa, a * ct],
                     [st, ct * ca, -ct * sa, a * st],
                     [0, sa, ca, d],
                     [0, 0, 0, 1.0]])


def numpy_fk(finger, q):
    T = finger.X_PB.copy()
    for (a, alpha, d, off), qi in zip(finger.dh, q):
        T = T @ dh(a, alpha, d, off + qi)
    return T


def random_joints(finger, rng):
    lo, hi = finger.joint_limits_rad[:, 0], finger.joint_limits_rad[:, 1]
    return lo + (hi - lo) * rng.random(finger.joints)


def test_model(hand):
    assert (hand.nq, hand.nu) == (20, 16)
    assert hand.finger_names == [f.name for f in hand.fingers]
    assert sum(f.joints for f in hand.fingers) == hand.nq
    for f in hand.fingers:
        assert f.dh.shape == (f.joints, 4) and f.S.shape == (f.joints, f.dofs)


def test_fk_matches_numpy_dh_chain(hand):
    rng = np.random.default_rng(1)
    for f in hand.fingers:
        for _ in range(5):
            q = random_joints(f, rng)
            frames = kin.finger_forward_kinematics(hand, f.name, q)
            assert frames.shape == (f.joints + 1, 4, 4)
            np.testing.assert_allclose(frames[-1], numpy_fk(f, q), atol=1e-12)
            np.testing.assert_allclose(kin.fingertip_position(hand, f.name, q), numpy_fk(f, q)[:3, 3], atol=1e-12)


def test_jacobian_matches_finite_differences(hand):
    rng = np.random.default_rng(2)
    for f in hand.fingers:
        q = random_joints(f, rng)
        J, Js = kin.finger_jacobian(hand, f.name, q)
        h = 1e-6
        for i in range(f.joints):
            dq = np.zeros(f.joints)
            dq[i] = h
            fd = (kin.fingertip_position(hand, f.name, q + dq) - kin.fingertip_position(hand, f.name, q - dq)) / (2 * h)
            np.testing.assert_allclose(J[:3, i], fd, atol=1e-8)
        np.testing.assert_allclose(Js, J @ f.S, atol=1e-12)  # (1.23)


def test_fk_matches_cli(hand):
    sigma = np.array([0.1, 0.5, 0.9, 0.4, -0.1, 0.6, 0.7, 0.8, 0.3, 0.2, 0.5, 0.4, 0.2, 0.1, 0.6, 0.5])
    obj = run_cli("kinematics", "fk", "--model", HAND, "--q", ",".join(map(repr, sigma)), "--json")
    tips = kin.fingertip_positions(hand, hand.joints_from_dofs(sigma))
    assert list(tips) == list(obj["fingertips"])
    for name, tip in obj["fingertips"].items():
        np.testing.assert_allclose(tips[name], tip["position_m"], atol=1e-12)
        f = hand.finger(name)
        q = hand.joints_from_dofs(sigma)[f.joint_offset:f.joint_offset + f.joints]
        _, Js = kin.finger_jacobian(hand, name, q)
        np.testing.assert_allclose(Js, obj["jacobians"][name], atol=1e-12)


@pytest.mark.parametrize("method", ["pinv", "dls", "fictitious", "synergy"])
def test_ik_reaches_a_reachable_target(hand, method):
    f = hand.finger("index")
    sigma_goal = (f.dof_limits_rad[:, 0] + f.dof_limits_rad[:, 1]) / 2 + 0.1
    target = kin.fingertip_position(hand, "index", f.S @ sigma_goal)
    r = kin.solve_finger_ik(hand, "index", target, method=method, tolerance_m=1e-7, record_history=True)
    assert r["status"] == "converged", r
    assert r["residual_m"] <= 1e-7
    np.testing.assert_allclose(kin.fingertip_position(hand, "index", r["q_rad"]), target, atol=1e-7)
    np.testing.assert_allclose(r["q_rad"], f.S @ r["sigma"], atol=1e-12)
    assert len(r["error_history_m"]) > 0


def test_ik_matches_cli(hand):
    target = [0.02, 0.1, 0.03]
    obj = run_cli("kinematics", "ik", "--model", HAND, "--finger", "medium", "--target", "0,0.5,0", "--json")
    r = kin.solve_finger_ik(hand, "medium", [0, 0.5, 0])
    assert r["status"] == obj["status"] == "unreachable"
    np.testing.assert_allclose(r["position_m"], obj["position_m"], atol=1e-9)
    hand_r = kin.solve_hand_ik(hand, {"index": target, "thumb": target})
    assert set(hand_r["fingers"]) == {"index", "thumb"} and hand_r["sigma"].shape == (16,)


def test_tendon_maps_round_trip(hand):
    lo = np.concatenate([f.dof_limits_rad[:, 0] for f in hand.fingers])
    hi = np.concatenate([f.dof_limits_rad[:, 1] for f in hand.fingers])
    sigma = lo + 0.3 * (hi - lo)
    servo = kin.servo_angles_from_dofs(hand, sigma)
    np.testing.assert_allclose(kin.dofs_from_servo_angles(hand, servo), sigma, atol=1e-9)
    assert kin.servo_move_time(hand, servo, servo) == 0.0
    assert kin.tendon_take_up(hand, "index", 1, 0.0) == 0.0
    q34, a34 = kin.fictitious_link(0.03, 0.02, 0.67, 0.5)
    # (1.13)-(1.19): the chord from the pair's base to its tip, planar closed form.
    tip = 0.03 * np.array([np.cos(0.5), np.sin(0.5)]) + 0.02 * np.array([np.cos(0.5 * 1.67), np.sin(0.5 * 1.67)])
    assert a34 == pytest.approx(np.hypot(*tip), abs=1e-12)
    assert q34 == pytest.approx(np.arctan2(tip[1], tip[0]), abs=1e-12)
    assert kin.sigma_from_fictitious_angle(0.03, 0.02, 0.67, q34) == pytest.approx(0.5, abs=1e-9)


def test_bad_inputs(hand):
    with pytest.raises(ValueError, match="q_rad"):
        kin.fingertip_position(hand, "index", np.zeros(2))
    with pytest.raises(ValueError, match=r"q_rad\[1\]"):
        kin.fingertip_position(hand, "index", [0, np.nan, 0, 0])
    with pytest.raises(ValueError, match="q_rad"):
        kin.fingertip_position(hand, "index", ["a", "b", "c", "d"])
    with pytest.raises(ValueError, match="q_rad"):
        kin.fingertip_position(hand, "index", np.zeros((2, 2)))
    with pytest.raises(ValueError, match="pinky"):
        kin.fingertip_position(hand, "pinky", np.zeros(4))
    with pytest.raises(ValueError, match="method"):
        kin.solve_finger_ik(hand, "index", [0, 0.1, 0], method="newton")
    with pytest.raises(ValueError, match="target_m"):
        kin.solve_finger_ik(hand, "index", [0, np.inf, 0])
    with pytest.raises(ValueError, match="sigma"):
        kin.servo_angles_from_dofs(hand, np.zeros(3))
    with pytest.raises(ValueError, match="no_such.yaml"):
        kin.load_hand_model("/nonexistent/no_such.yaml")
    with pytest.raises(ValueError):
        kin.parse_hand_model("name: x\nfingers: 3\n", "inline")


def test_models_by_name(hand, tmp_path, monkeypatch):
    """A model name resolves through the run-time search (core/model_path.hpp), as in the CLI."""
    import bioaware.impedance as imp
    import bioaware.softness as soft
    by_name = kin.load_hand_model("the_first_hand")
    assert by_name.name == hand.name and by_name.nq == hand.nq and by_name.nu == hand.nu
    assert np.array_equal(by_name.finger("index").X_PB, hand.finger("index").X_PB)
    assert imp.load_vsa_experiment("awas").sample_time_s == imp.load_vsa_experiment(
        model_path("vsa", "awas.yaml")).sample_time_s
    assert soft.load_fyd2_model("fyd2").stretch_max_rad == soft.default_fyd2_model().stretch_max_rad
    with pytest.raises(ValueError, match="no_such_hand"):
        kin.load_hand_model("no_such_hand")
    # $BIOAWARE_MODEL_PATH comes first: a copy there, renamed, is found by its own name.
    (tmp_path / "models" / "hands").mkdir(parents=True)
    (tmp_path / "models" / "hands" / "my_hand.yaml").write_text(open(HAND).read())
    monkeypatch.setenv("BIOAWARE_MODEL_PATH", str(tmp_path / "models"))
    assert kin.load_hand_model("my_hand").nq == hand.nq
