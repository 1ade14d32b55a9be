"""Softness displays from Python (thesis ch. 4-5): area segmentation on images, FYD, FYD-2 sessions.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/softness_example.py
"""
import numpy as np

import bioaware.softness as soft

# %% A synthetic camera frame (uint8 H x W x 3, BGR) with a 120 mm^2 contact.
frame = soft.synthetic_frame(area_mm2=120.0, seed=3)
background = soft.synthetic_frame(area_mm2=120.0, seed=4, background=True)
print("thesis threshold (4.1):", soft.segment_thesis(frame, 110, 1200.0))
seg = soft.AutoSegmenter()
seg.set_background(background)
print("automatic:", seg.segment(frame, 1200.0))

# %% FYD: Initialization (stiffness -> crown position) for the table 4.1 specimens.
fyd = soft.default_fyd_model()
for s in fyd.specimens:
    print(f"{s['name']}: {s['stiffness_N_per_m']:.0f} N/m -> crown "
          f"{soft.initialization_crown(fyd, s['stiffness_N_per_m']) * 1e3:.2f} mm (table 4.1: {s['crown_m'] * 1e3:.2f})")

# %% FYD-2 contact model (5.3)-(5.5) over an array of indentations.
m = soft.default_fyd2_model()
d = np.linspace(0.002, 0.010, 5)
print("A_mo [mm^2]:", np.round(soft.model_contact_area(d, m.finger_radius_m, m.half_length_m) * 1e6, 1))

# %% A 3 s constant-stiffness session with the improved controller (ch. 5.3.2).
r = soft.run_session(m, "stiffness", improved=True, duration_s=3.0, render_frames=False)
print(f"stiffness RMSE {r['stiffness_rmse_N_per_mm']:.4f} N/mm over {r['stiffness_samples']} samples, safety {r['safety']}")
