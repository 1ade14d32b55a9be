"""The device runtime from Python (thesis ch. 5): the simulated FYD-2 ticked by hand with the
finger-press profile, as `softness track`, the dashboard and the fault matrix tick it.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/runtime_example.py
"""
import bioaware.runtime as rt
import bioaware.softness as soft

m = soft.default_fyd2_model()
print("controllers from the model file:", m.controllers["thesis_stiffness"])

# %% One press of the improved stiffness loop (sigma_r = 1 N/mm), 1 kHz ticks.
dev = rt.Fyd2Device(m, "improved", seed=3)
dev.configure("stiffness", m.sigma_ref_N_per_m)
finger = rt.FingerPress(m)
finger.press(m.finger["max_force_N"], count=1)
r = None
for k in range(int(1.5 / dev.dt_s)):
    r = dev.tick(True, finger.step(r.force_N if r else 0.0, dev.dt_s))
    if k % 250 == 0:
        print(f"t {r.t_s:4.2f} s  depth {r.depth_true_m * 1e3:5.2f} mm  force {r.force_N:4.2f} N  "
              f"stiffness {r.stiffness_true_N_per_m * 1e-3:4.2f} N/mm  safety {dev.safety}")

# %% The same device in a whole session, with its figures.
s = rt.run_session(m, "stiffness", improved=True, duration_s=3.0, render_frames=False)
print(f"session: RMSE {s['stiffness_rmse_N_per_mm']:.4f} N/mm over {s['stiffness_samples']} samples")
