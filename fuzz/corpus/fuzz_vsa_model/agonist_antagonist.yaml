# Agonist-antagonist VSA with cubic springs (thesis sec. 3.5.2, eqs. (3.36)-(3.37), table 3.1).
model:
  name: agonist_antagonist
  kind: agonist_antagonist
  link_inertia_kgm2: 0.0179          # J_L, table 3.1
  link_damping_Nms_per_rad: 0.0127   # S_L, table 3.1
  motor1_inertia_kgm2: 1.0e-4        # J_1, table 3.1
  motor1_damping_Nms_per_rad: 0.0127 # S_1, table 3.1
  motor2_inertia_kgm2: 1.0e-4        # J_2 = J_1, table 3.1
  motor2_damping_Nms_per_rad: 0.0127 # S_2 = S_1, table 3.1
  # K, table 3.1 (printed "10 F/m^3"; for the angular springs of (3.37) the unit is N m/rad^3).
  cubic_spring_Nm_per_rad3: 10.0
  torque_full_scale_Nm: 2.0          # issue 3: 2 N m sensor, sigma = 0.2% FS

# The simulated experiment of fig. 3.7: sinusoids plus sawtooth on both motors, tau_ext = 0.
# tau1 = c + m, tau2 = -c + m: the co-contraction c (sine + sawtooth) sets the stiffness,
# the common part m moves the link.
experiment:
  duration_s: 10.0
  internal_step_s: 1.0e-4
  sample_time_s: 1.0e-3
  encoder_bits: 14
  torque_noise_fraction: 0.002
  seed: 7
  tau1:
    offset_Nm: 0.12
    sines:
      - {amplitude_Nm: 0.06, frequency_Hz: 0.3}
      - {amplitude_Nm: 0.05, frequency_Hz: 1.1}
      - {amplitude_Nm: 0.03, frequency_Hz: 2.3}
    sawtooth: {amplitude_Nm: 0.1, period_s: 2.5}
  tau2:
    offset_Nm: -0.12
    sines:
      - {amplitude_Nm: -0.06, frequency_Hz: 0.3}
      - {amplitude_Nm: 0.05, frequency_Hz: 1.1}
      - {amplitude_Nm: 0.03, frequency_Hz: 2.3}
    sawtooth: {amplitude_Nm: -0.1, period_s: 2.5}

observers:
  # The thesis's own tuning (3.38)-(3.41): Q = I, R = 1e4 I, x0 = 0, P0 = 1e3 I, alpha = 1000.
  baseline:
    derivative: {kind: backward_difference}
    ekf:
      Q_diag: [1.0, 1.0, 1.0, 1.0]
      R_diag: [1.0e4, 1.0e4]
      x0: [0, 0, 0, 0]
      P0_diag: [1.0e3, 1.0e3, 1.0e3, 1.0e3]
    stiffness: {law: gradient, alpha: 1000.0, initial_Nm_per_rad: 0.0}
    spring_torque: sensor
  improved:
    derivative: {kind: savitzky_golay, half_window: 20, degree: 3}
    ekf:
      Q_diag: [1.0e-10, 1.0e-6, 1.0e-6, 1.0e-6]
      R_diag: [1.0e-8, 1.0e-4]
      x0: [0, 0, 0, 0]
      P0_diag: [1.0, 1.0, 1.0e4, 1.0e4]
    stiffness: {law: rls, forgetting: 0.995, p0: 1.0e4, terms: [d1_rate, d1_d1_rate, d1sq_d1_rate, d2_rate, d2_d2_rate, d2sq_d2_rate], initial_Nm_per_rad: 0.0}
    spring_torque: sensor
