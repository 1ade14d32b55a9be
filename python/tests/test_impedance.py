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


def test_observe_matches_cli_with_a_model_as_config(tmp_path):
    """`observe` and `impedance observe --config agonist_antagonist --truth`: the same result."""
    log_csv, truth_csv, est_csv = (str(tmp_path / n) for n in ("log.csv", "truth.csv", "est.csv"))
    sim = run_cli("impedance", "simulate", "--model", "agonist_antagonist", "--duration", 4, "--out", log_csv,
                  "--truth", truth_csv, "--json")
    cli = run_cli("impedance", "observe", "--log", log_csv, "--config", "agonist_antagonist", "--truth", truth_csv,
                  "--out", est_csv, "--json")
    ours = imp.observe(log_csv, config="agonist_antagonist", truth=truth_csv, log_name=log_csv)
    series = ours.pop("series")
    assert ours == cli
    assert ours["errors"]["stiffness_mre"] < 0.03  # the model's own tuning, Sigma from its sensor
    est = imp.read_impedance_estimates(est_csv)
    np.testing.assert_array_equal(est.stiffness_Nm_per_rad, series.stiffness_Nm_per_rad)
    # The same from arrays: the simulated run as log and as truth.
    experiment = imp.load_vsa_experiment("agonist_antagonist")
    summary = imp.simulate_experiment(experiment, duration_s=4.0)
    assert summary["samples"] == sim["samples"]
    from_run = imp.observe(summary["run"], config="agonist_antagonist", truth=summary["run"])
    assert from_run["final"] == pytest.approx(cli["final"], rel=1e-12)


def test_observe_overrides_only_what_is_given(tmp_path):
    tuning = imp.load_observer_tuning("agonist_antagonist")
    assert tuning.model.name == "agonist_antagonist" and tuning.config.spring_torque == "sensor"
    assert tuning.config.B1 == tuning.model.B1
    bare = imp.load_observer_tuning("observer_default")
    assert bare.model is None and bare.config.spring_torque == "motor_equation"
    run = imp.simulate(imp.load_vsa_experiment("agonist_antagonist"), duration_s=3.0)
    with pytest.raises(ValueError, match="B1_kg_m2"):
        imp.observe(run)  # the default tuning's motor equation needs B1
    a = imp.observe(run, config="agonist_antagonist")
    b = imp.observe(run, config="agonist_antagonist", spring_torque="motor_equation")
    assert a["final"] != b["final"]  # given: it overrides the model's 'sensor'
    c = imp.observe(run, config="agonist_antagonist", motor_inertia_kgm2=tuning.model.B1)
    assert c["final"] == a["final"]  # the model's own B1 given: nothing changes


def test_observe_names_estimates_that_cannot_be(tmp_path):
    log_csv, est_csv = str(tmp_path / "log.csv"), str(tmp_path / "est.csv")
    run_cli("impedance", "simulate", "--model", "agonist_antagonist", "--duration", 6, "--out", log_csv, "--json")
    args = ("impedance", "observe", "--log", log_csv, "--motor-inertia", 1e-4, "--motor-damping", 0.0127,
            "--observer", "combined", "--config", "agonist_antagonist", "--out", est_csv, "--json")
    cli = run_cli(*args)
    ours = imp.observe(log_csv, config="agonist_antagonist", observer="combined", motor_inertia_kgm2=1e-4,
                       motor_damping_Nms_per_rad=0.0127, log_name=log_csv)
    ours.pop("series")
    assert ours == cli
    assert any("stiffness estimate" in w for w in cli["warnings"]), cli["warnings"]
    with pytest.warns(UserWarning, match="estimate"):
        imp.run_observer("combined", imp.load_observer_tuning("agonist_antagonist").config, log_csv)


def test_simulate_experiment_matches_cli_with_faults(tmp_path):
    plan = tmp_path / "plan.yaml"
    plan.write_text("seed: 3\nfaults:\n  - {kind: drop, start_s: 0.2, duration_s: 0.4, probability: 0.5}\n")
    log_csv, truth_csv = str(tmp_path / "log.csv"), str(tmp_path / "truth.csv")
    cli = run_cli("impedance", "simulate", "--model", "awas", "--duration", 1, "--seed", 4, "--faults", str(plan),
                  "--out", log_csv, "--truth", truth_csv, "--json")
    ours = imp.simulate_experiment("awas", duration_s=1.0, seed=4, faults=str(plan))
    log, run = ours.pop("log"), ours.pop("run")
    ours["faults"]["plan"] = cli["faults"]["plan"]  # the CLI names the plan by the path it was given
    assert ours == cli
    np.testing.assert_array_equal(imp.read_impedance_log(log_csv), log)
    truth = imp.read_impedance_truth(truth_csv)
    np.testing.assert_array_equal(truth["stiffness_Nm_per_rad"], run.stiffness_true_Nm_per_rad)
    with pytest.raises(ValueError, match="duration_s"):
        imp.simulate_experiment("awas", duration_s=float("inf"))
    with pytest.raises(ValueError, match="of memory"):
        imp.simulate_experiment("awas", duration_s=1e9)


def test_search_regime_matches_cli(tmp_path):
    out = str(tmp_path / "cells.csv")
    cli = run_cli("impedance", "search-regime", "--model", "awas", "--quick", "--json")
    ours = imp.search_regime("awas", quick=True, out_csv=out)
    rows = ours.pop("rows")
    assert ours == cli
    assert len(rows) == cli["cells"] == 4
    assert min(r["distance"] for r in rows) == pytest.approx(cli["closest"]["distance"], rel=1e-12)
    with open(out) as f:
        assert len(f.readlines()) == 5
    with pytest.raises(ValueError, match="factor"):
        imp.search_regime("awas", quick=True, factor=0.5)
