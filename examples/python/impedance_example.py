"""Impedance observers from Python (thesis ch. 3): simulate an AwAS, observe it over the log and step by step.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/impedance_example.py
"""
import os

import numpy as np

import bioaware.impedance as imp

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")

# %% The AwAS of (3.31)-(3.35) and its simulated experiment (2 s here).
exp = imp.load_vsa_experiment(os.path.join(ROOT, "models", "vsa", "awas.yaml"))
run = imp.simulate(exp, duration_s=2.0)
print(len(run), "samples; columns", imp.LOG_COLUMNS)

# %% The whole log at once: the improved decoupled observer (3.25)-(3.30).
series = imp.run_observer("decoupled", exp.improved, run)
errors = imp.mean_relative_errors(series, run, exp.sample_time_s, 1.0)
print(f"final K = {series.stiffness_Nm_per_rad[-1]:.2f} N m/rad (true {run.stiffness_true_Nm_per_rad[-1]:.2f}),"
      f" I = {series.inertia_kgm2[-1]:.4g} kg m^2 (true {run.inertia_true_kgm2:.4g})")
print("mean relative errors after 1 s:", {k: round(v, 4) for k, v in errors.items()})

# %% Step by step, as a real-time loop would call it.
obs = imp.ImpedanceObserver("decoupled", exp.improved)
for row in run.log[:300]:
    status = obs.step_row(row)
print("after 300 samples:", status, obs.estimate())

# %% The model itself: Sigma and dSigma/dq (3.32)-(3.33), vectorised over q.
q = np.linspace(-0.2, 0.2, 5)
print("Sigma [N m]:", np.round(imp.elastic_torque(exp.model, q, 0.0, 0.1), 3))
print("K [N m/rad]:", np.round(imp.link_stiffness(exp.model, q, 0.0, 0.1), 3))
