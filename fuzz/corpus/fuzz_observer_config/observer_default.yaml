# Default tuning of `bioaware impedance observe` for a VSA it was never tuned for: the
# `improved` observer with settings that depend only on the 1 kHz sampling and 14-bit encoders,
# not on the actuator's size. Override with --config FILE (same format).
derivative: {kind: savitzky_golay, half_window: 20, degree: 3}   # 41 ms window, 20 ms latency
ekf:
  # Process noise: q is integrated exactly (tiny), q' takes the unmodelled torque, the
  # parameters 1/I and N/I may wander slowly; measurement noise of the smoothed q and q'.
  Q_diag: [1.0e-10, 1.0e-6, 1.0e-6, 1.0e-6]
  R_diag: [1.0e-8, 1.0e-4]
  x0: [0, 0, 0, 0]
  P0_diag: [1.0, 1.0, 1.0e4, 1.0e4]
# RLS on Sigma' = (a + b d1 + c d1^2 + e th2) d1' + (f + g d1) th2', d1 = q - th1: the stiffness
# of any smooth Sigma(q - th1, th2) expanded to second order in the deflection and first order
# in th2 around the recent past (100 ms memory: lambda = 0.99 at 1 kHz).
stiffness:
  law: rls
  forgetting: 0.99
  p0: 1.0e4
  terms: [d1_rate, d1_d1_rate, d1sq_d1_rate, theta2_d1_rate, theta2_rate, d1_theta2_rate]
  initial_Nm_per_rad: 0.0
# Sigma for the stiffness update from the motor equation (needs only B1, D1, as sec. 3.4.3);
# the CLI's --spring-torque sensor switches to the tau_spring_Nm column.
spring_torque: motor_equation
