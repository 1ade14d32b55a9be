"""Force/torque sensing from Python (thesis ch. 6): contact points from many wrenches, calibration.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/ftsense_example.py
"""
import numpy as np

import bioaware.ftsense as ft

# %% An ellipsoidal fingertip (6.16) and 10 000 wrenches in one call (the loop runs in C++).
surface = ft.Surface({"type": "ellipsoid", "A": [[1.0, 0, 0], [0, 10.0 / 12, 0], [0, 0, 0.5]], "R": 0.010})
rng = np.random.default_rng(0)
W = np.column_stack([rng.normal(0, 0.5, 10_000), rng.normal(0, 0.5, 10_000), -rng.uniform(1, 5, 10_000),
                     rng.normal(0, 0.01, (10_000, 3))])
res = ft.detect_contact(surface, W)
print(f"{res['contact'].sum()} contacts out of {len(W)};",
      {name: int((res["status"] == i).sum()) for i, name in enumerate(ft.STATUS_NAMES)})

# %% One wrench: the dict says why there is no contact when there is none.
print(ft.detect_contact(surface, [0, 0, -2, 0, 0.1, 0])["reason"])

# %% The 36-axis sensorized object: simulated rig, global calibration (6.9)-(6.13), evaluation.
model = ft.load_sensor_model()
data = ft.simulate_rig(model, [[1], [2], [3], [4], [5], [6]], per_set=20, seed=1)
cal = ft.calibrate(data, "global", full_scale=model.full_scale)
test = ft.simulate_rig(model, [[1, 3], [2, 4], [5, 2]], per_set=10, seed=7)
ev = ft.evaluate(cal, test, faces=[1, 2, 3, 4, 5])
print(f"global calibration: fit {cal.fit_rms_percent_fs:.3f} % FS, test {ev['faces_rms_percent_fs']:.3f} % FS")

# %% Contact on the sensorized object's ellipsoid patch of face 1 (fig. 6.2), from estimated wrenches.
patch = ft.patch_surface(model, 1, "ellipsoid")
print(patch)
