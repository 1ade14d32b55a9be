"""Grasp analysis from Python (thesis ch. 1.5 and 2): G, quasi-static system, synergies, optimal grasp.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/grasp_example.py
"""
import os

import numpy as np

import bioaware.grasp as grasp
import bioaware.kinematics as kin

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
hand = kin.load_hand_model(os.path.join(ROOT, "models", "hands", "the_first_hand.yaml"))

# %% A three-finger grasp through the CLI's request contract (docs/grasp.md).
Q = [0.1, 0.9, 1.2, 0.9, 0, 0.6, 0.6, 0.4, 0.6, 0.6, 0.4, 0, 0.6, 0.6, 0.4, 0, 0, 0.6, 0.6, 0.4]
S1 = [[1], [1], [1], [1], [0], [1], [1], [0.67], [1], [1], [0.67], [0], [1], [1], [0.67], [0], [0], [1], [1], [0.67]]
out = grasp.analyze({
    "hand": os.path.join(ROOT, "models", "hands", "the_first_hand.yaml"), "q_joints_rad": Q,
    "contacts": [{"finger": "thumb"}, {"finger": "index"}, {"finger": "medium", "type": "soft_finger"}],
    "contact_stiffness_N_per_m": 1000, "joint_stiffness_Nm_per_rad": 2,
    "synergy": {"kind": "soft", "S": S1}, "input": [0.05]})
G, J, Kc = np.array(out["G"]), np.array(out["J"]), np.array(out["Kc"])
print("G:", G.shape, "J:", J.shape, "epsilon:", out["quality"]["ferrari_canny_epsilon"])

# %% The same grasp with the low-level pieces: (2.6)-(2.7), soft synergies (2.14), (2.8).
sol = grasp.solve_quasi_static(G, J, Kc)
soft = grasp.soft_position_map(sol.Q_tau, 2.0, np.array(S1))
resp = grasp.grasp_response(sol, soft["dq_per_input"] @ [0.05], np.zeros(6))
print("internal force variation |G df| =", np.linalg.norm(G @ resp["df"]))

# %% Adaptive synergies that imitate the soft one (2.28), and the thesis's condition (2.30).
R = grasp.adaptive_from_soft_position_controlled(soft["dq_per_input"], 2.0, sol.Q_tau, 1.0)
print("adaptive map:", R["status"], "| (2.30):", grasp.thesis_condition_230(soft["dq_per_input"], R["matrix"], 1.0)["status"])

# %% The optimal compliant grasp of the ch. 1.5.2 ball (1.27)-(1.35).
r = grasp.solve_optimal_grasp(**grasp.ball_problem(hand, 1000.0, 1.0, 0.1))
print(f"optimal grasp: feasible={r['feasible']}, |tau| = {r['cost']:.4f} N m, f = {np.round(r['f'], 3)}")
