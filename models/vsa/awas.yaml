# AwAS, the Actuator with Adjustable Stiffness of IIT (thesis sec. 3.5.1, eqs. (3.31)-(3.35), table 3.2).
# The thesis gives the structure and table 3.2 (stiffness 30-130 N m/rad, 80 N m peak output torque,
# harmonic drive ratio 50, 0.27 m long, 1.8 kg) but not k_s, r0, n, inertias or dampings: the values
# below are our choices, each justified beside it. Motor values are reflected through the
# transmissions, as the thesis does ("already scaled by the transmission ratios").
model:
  name: awas
  kind: awas
  # k_s: chosen with r0 so that K = 2 k_s r^2 (3.33) spans table 3.2's 30-130 N m/rad:
  # r = 57.0 mm gives 130 N m/rad, r = 27.4 mm gives 30 N m/rad.
  spring_rate_N_per_m: 20000.0
  lever_arm_r0_m: 0.0570
  # n = lead / 2 pi for a 10 mm-lead ball screw (a common catalogue lead): 18.6 rad of theta2
  # moves the lever over the 27.4-57.0 mm range.
  ballscrew_ratio_m_per_rad: 0.0015915
  # End stop of the lever: r never goes below the 30 N m/rad end of table 3.2's range
  # (and never above r0), whatever the stiffness motor does.
  lever_arm_min_m: 0.0274
  # Link: 0.5 kg arm of table 3.2's 0.27 m about its end (m L^2 / 3 = 0.012) plus a 0.5 kg
  # payload at 0.27 m (0.036): about 0.05 kg m^2.
  link_inertia_kgm2: 0.05
  # Link viscous damping: our choice (output bearing and seals), damping ratio ~0.1-0.2 over the range.
  link_damping_Nms_per_rad: 0.3
  # Link motor: frameless brushless rotor of ~6e-5 kg m^2 (order of the Emoteq HT series)
  # times the harmonic drive ratio 50^2 = 2500.
  motor1_inertia_kgm2: 0.15
  # Harmonic-drive viscous friction reflected to the output: our choice.
  motor1_damping_Nms_per_rad: 1.5
  # Stiffness motor (Faulhaber DC + gearhead, seen at the ball-screw shaft): our choice.
  motor2_inertia_kgm2: 2.0e-4
  motor2_damping_Nms_per_rad: 0.05
  # Torque sensors sized to table 3.2's 80 N m peak output torque (noise sigma = 0.2 % FS).
  torque_full_scale_Nm: 80.0

# The simulated experiment of fig. 3.5: sinusoidal torques on both motors, tau_ext = 0.
experiment:
  duration_s: 10.0
  internal_step_s: 1.0e-4
  sample_time_s: 1.0e-3
  encoder_bits: 14
  torque_noise_fraction: 0.002
  seed: 3
  # The link motor's torque moves the link (`motion`), the stiffness motor's sets the lever
  # (`stiffness`); a regime (below) scales the two apart.
  tau1:
    motion:  # amplitudes keep the link within table 3.2's +-120 deg range of motion
      sines:
        - {amplitude_Nm: 14.0, frequency_Hz: 1.3}
        - {amplitude_Nm: 10.0, frequency_Hz: 3.1}
  tau2:
    stiffness:
      # tau2 = a sin(w t) moves theta2 over ~2a/(D2 w) = 17.8 rad (the full lever range) and back;
      # the offset balances the mean ball-screw load tau_r (3.35).
      offset_Nm: -0.01
      sines:
        - {amplitude_Nm: 0.7, frequency_Hz: 0.25}

observers:
  # The thesis's own tuning (sec. 3.5.1): Q = 1e-3 I, R = 1e-3 I, x0 = 0, P0 = 1e4 I, alpha = 2000,
  # backward differences (3.30).
  baseline:
    derivative: {kind: backward_difference}
    ekf:
      Q_diag: [1.0e-3, 1.0e-3, 1.0e-3, 1.0e-3]
      R_diag: [1.0e-3, 1.0e-3]
      x0: [0, 0, 0, 0]
      P0_diag: [1.0e4, 1.0e4, 1.0e4, 1.0e4]
    stiffness: {law: gradient, alpha: 2000.0, initial_Nm_per_rad: 0.0}
    spring_torque: sensor
  # Ours (docs/impedance.md): Savitzky-Golay derivatives, RLS stiffness, EKF noise from the sensors.
  improved:
    derivative: {kind: savitzky_golay, half_window: 20, degree: 3}
    ekf:
      Q_diag: [1.0e-10, 1.0e-6, 1.0e-6, 1.0e-6]
      R_diag: [1.0e-8, 1.0e-4]
      x0: [0, 0, 0, 0]
      P0_diag: [1.0, 1.0, 1.0e4, 1.0e4]
    stiffness: {law: rls, forgetting: 0.998, p0: 1.0e4, terms: [d1_rate, d1sq_d1_rate, theta2_d1_rate, theta2sq_d1_rate, d1_theta2_rate, theta2_d1_theta2_rate], initial_Nm_per_rad: 0.0}
    spring_torque: sensor

# The figure this experiment reproduces: fig. 3.5's mean relative errors.
thesis_figure: {id: fig3.5, stiffness_mre: 0.051, damping_mre: 0.067, inertia_mre: 0.098}

# `bioaware impedance search-regime --model awas`: the grid over what the thesis leaves open
# (docs/impedance.md, "The thesis regime"); every combination is a cell.
regime_search:
  sample_time_s: [1.0e-3, 5.0e-4, 2.0e-4, 1.0e-4]
  motion_scale: [0.1, 0.25, 0.5, 1.0]
  frequency_scale: [0.25, 0.5, 1.0]
  # tau2's sine at a quarter of its amplitude keeps the lever's sweep 2a/(D2 w) within its
  # range when the frequencies are quartered; at full amplitude it rests on an end stop.
  stiffness_variation_scale: [0.25, 1.0]
  sensors:  # encoder resolution with the torque sensors' noise, from the hard regime's to none
    - {encoder_bits: 14, torque_noise_fraction: 2.0e-3}
    - {encoder_bits: 20, torque_noise_fraction: 2.0e-5}
    - {encoder_bits: 20, torque_noise_fraction: 0.0}
    - {encoder_bits: 32, torque_noise_fraction: 0.0}
  discrete_model: [printed, corrected]
  angle_unit: [rad, deg]
  quick:  # the tests' grid
    duration_s: [3.0]
    sample_time_s: [1.0e-3, 2.0e-4]
    motion_scale: [0.25, 1.0]

# Regimes (include/bioaware/impedance/regime.hpp): the experiment above is the "hard" one; each
# entry here replaces some of its settings. The thesis does not give its sample time, input
# amplitudes, sensors, discrete form or angle unit: these values were chosen by
# `bioaware impedance search-regime --model awas` (docs/impedance.md, "The thesis regime").
regimes:
  thesis:
    sample_time_s: 2.0e-4
    motion_scale: 0.1
    frequency_scale: 0.25
    stiffness_variation_scale: 0.25
    encoder_bits: 32
    torque_noise_fraction: 0.0
    discrete_model: printed
    angle_unit: deg

# When the combined observer (3.22)-(3.24) converges (docs/impedance.md): in the thesis regime,
# every start x link torque x angle unit; `figures` is the cell the report shows.
combined_conditions:
  start: [printed, 0.1, 0.3]          # x0 = 0 as printed, or every estimate (1 + e) x the truth
  tau_ext_amplitude_Nm: [0.0, 0.5]    # chosen: a third of the thesis regime's link-motor torque
  tau_ext_frequency_Hz: 0.7           # chosen: between the two motion frequencies
  angle_unit: [rad, deg]
  figures: {start: 0.1, tau_ext_amplitude_Nm: 0.5, angle_unit: rad}
