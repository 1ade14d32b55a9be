"""bioaware.impedance against `impedance simulate|observe` (C++), step by step, and NumPy."""
import os

import numpy as np
import pytest

import bioaware.impedance as imp
from conftest import model_path, run_cli

AWAS = model_path("vsa", "awas.yaml")
DEFAULT = model_path("vsa", "observer_default.yaml")


@pytest.fixture(scope="module")
def experiment():
    return imp.load_vsa_experiment(AWAS)


@pytest.fixture(scope="module")
def run(experiment):
    return imp.simulate(experiment, duration_s=2.0)


def test_simulate_and_observe_match_cli(tmp_path, experiment):
    log_csv, est_csv = str(tmp_path / "log.csv"), str(tmp_path / "est.csv")
    sim = run_cli("impedance", "simulate", "--model", AWAS, "--duration", 2, "--out", log_csv, "--json")
    ours = imp.simulate(experiment, duration_s=2.0)
    assert len(ours) == sim["samples"] == 2001
    log = imp.read_impedance_log(log_csv)
    np.testing.assert_allclose(log, ours.log, rtol=1e-12, atol=1e-15)
    k = ours.stiffness_true_Nm_per_rad
    assert [k.min(), k.max()] == pytest.approx(sim["stiffness_range_Nm_per_rad"], rel=1e-12)
    obj = run_cli("impedance", "observe", "--log", log_csv, "--motor-inertia", sim["motor_inertia_kgm2"],
                  "--motor-damping", sim["motor_damping_Nms_per_rad"], "--out", est_csv, "--json")
    T = (log[-1, 0] - log[0, 0]) / (len(log) - 1)
    config = imp.load_observer_config(DEFAULT, T)
    config.B1, config.D1 = sim["motor_inertia_kgm2"], sim["motor_damping_Nms_per_rad"]
    config.spring_torque = "motor_equation"
    series = imp.run_observer("decoupled", config, log)
    for key, ours_v in (("stiffness_Nm_per_rad", series.stiffness_Nm_per_rad[-1]),
                        ("damping_Nms_per_rad", series.damping_Nms_per_rad[-1]),
                        ("inertia_kgm2", series.inertia_kgm2[-1])):
        assert ours_v == pytest.approx(obj["final"][key], rel=1e-9)
    est = np.genfromtxt(est_csv, delimiter=",", names=True)
    np.testing.assert_allclose(est["stiffness_Nm_per_rad"], series.stiffness_Nm_per_rad, rtol=1e-9)


def test_step_by_step_equals_the_batch(experiment, run):
    config = experiment.improved
    batch = imp.run_observer("combined", config, run)
    obs = imp.ImpedanceObserver("combined", config)
    log = run.log
    out = []
    for row in log[:500]:
        status = obs.step(*row)
        if status == "ok":
            out.append(obs.estimate()["stiffness_Nm_per_rad"])
    assert obs.lag == batch.lag
    np.testing.assert_allclose(out, batch.stiffness_Nm_per_rad[:len(out)], rtol=0, atol=0)
    assert obs.step_row(np.full(8, np.nan)) == "rejected_non_finite"
    assert obs.rejected_samples == 1


def test_errors_match_numpy(experiment, run):
    series = imp.run_observer("decoupled", experiment.improved, run)
    T = experiment.sample_time_s
    errs = imp.mean_relative_errors(series, run, T, 0.5)
    t = series.t_s
    keep = t >= 0.5 - 1e-12
    k = np.rint(t[keep] / T).astype(int)
    truth = run.stiffness_true_Nm_per_rad[k]
    est = series.stiffness_Nm_per_rad[keep]
    rel = np.where(np.isfinite(est), np.abs(est - truth) / np.abs(truth), 1.0)
    assert errs["stiffness_mre"] == pytest.approx(rel.mean(), rel=1e-12)
    inertia = series.inertia_kgm2[keep]
    rel_i = np.where(np.isfinite(inertia), np.abs(inertia - run.inertia_true_kgm2) / run.inertia_true_kgm2, 1.0)
    assert errs["inertia_mre"] == pytest.approx(rel_i.mean(), rel=1e-12)


def test_model_functions_match_finite_differences(experiment):
    model = experiment.model
    q = np.linspace(-0.3, 0.3, 7)
    th1, th2 = 0.05, 0.2
    h = 1e-7
    fd = (imp.elastic_torque(model, q + h, th1, th2) - imp.elastic_torque(model, q - h, th1, th2)) / (2 * h)
    np.testing.assert_allclose(imp.link_stiffness(model, q, th1, th2), fd, rtol=1e-6)
    # (3.34): r = r0 - n theta2 inside the end stops
    assert imp.lever_arm(model, 0.0) == pytest.approx(model.r0)
    x = np.array([0.1, 0.0, 0.0, 0.0, 0.2, 0.0])
    dx = imp.vsa_dynamics(model, x, 0.0, 0.0, 0.0)
    # (3.10): I q'' + N q' + Sigma = tau_ext
    assert dx[1] == pytest.approx(-imp.elastic_torque(model, 0.1, 0.0, 0.2) / model.I, rel=1e-12)


def test_bad_inputs(tmp_path, experiment):
    with pytest.raises(ValueError, match="log"):
        imp.run_observer("decoupled", experiment.improved, np.zeros((10, 7)))
    with pytest.raises(ValueError, match="log"):
        imp.run_observer("decoupled", experiment.improved, np.array([["a"] * 8]))
    with pytest.raises(ValueError, match="kind"):
        imp.run_observer("kalman", experiment.improved, np.zeros((10, 8)))
    with pytest.raises(ValueError, match="duration_s"):
        imp.simulate(experiment, duration_s=-1.0)
    with pytest.raises(ValueError, match="seed"):
        imp.simulate(experiment, duration_s=0.1, seed=-1)
    with pytest.raises(ValueError, match="x"):
        imp.vsa_dynamics(experiment.model, np.zeros(5), 0, 0, 0)
    with pytest.raises(ValueError, match="nope.yaml"):
        imp.load_vsa_experiment(str(tmp_path / "nope.yaml"))
    bad = tmp_path / "log.csv"
    bad.write_text("t_s,q_rad,theta1_rad\n0,0,0\n0.001,0,0\n")
    with pytest.raises(ValueError, match="theta2_rad"):
        imp.read_impedance_log(str(bad))
    cfg = experiment.improved
    with pytest.raises(ValueError, match="B1"):
        cfg.B1 = float("nan")
    with pytest.raises(ValueError, match="spring_torque"):
        cfg.spring_torque = "magic"
