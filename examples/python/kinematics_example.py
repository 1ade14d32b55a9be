"""Kinematics of THE First Hand from Python (thesis ch. 1): FK, Jacobians, IK, tendon maps.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/kinematics_example.py
"""
import os

import numpy as np

import bioaware.kinematics as kin

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")

# %% Load the hand: 5 fingers, 20 joints, 16 actuated DoF.
hand = kin.load_hand_model(os.path.join(ROOT, "models", "hands", "the_first_hand.yaml"))
print(hand)

# %% Forward kinematics at a half-closed pose (q = S sigma, (1.20)-(1.22)).
lo = np.concatenate([f.dof_limits_rad[:, 0] for f in hand.fingers])
hi = np.concatenate([f.dof_limits_rad[:, 1] for f in hand.fingers])
sigma = lo + 0.4 * (hi - lo)
q = hand.joints_from_dofs(sigma)
for name, tip in kin.fingertip_positions(hand, q).items():
    print(f"{name:>7s} tip [mm]: {np.round(tip * 1e3, 1)}")

# %% The index's Jacobian and J S (1.23).
index = hand.finger("index")
q_index = q[index.joint_offset:index.joint_offset + index.joints]
J, J_sigma = kin.finger_jacobian(hand, "index", q_index)
print("index J S (linear rows):\n", np.round(J_sigma[:3], 4))

# %% Closed-loop IK to a point 5 mm away, with the fictitious link (1.13)-(1.19).
target = kin.fingertip_position(hand, "index", q_index) + np.array([0.0, 0.0, -0.005])
r = kin.solve_finger_ik(hand, "index", target, method="fictitious")
print(f"IK: {r['status']} after {r['iterations']} iterations, residual {r['residual_m']:.1e} m")

# %% Servo angles of the tendons (1.4)-(1.5) and the time the servos take to get there.
servo = kin.servo_angles_from_dofs(hand, sigma)
print("servo angles [deg]:", np.round(np.degrees(servo), 1))
print(f"move from rest: {kin.servo_move_time(hand, kin.servo_angles_from_dofs(hand, hand.rest_dofs()), servo):.2f} s")
