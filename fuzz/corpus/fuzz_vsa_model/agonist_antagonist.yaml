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
  torque_full_scale_Nm: 2.0          # a 2 N m torque sensor; its noise sigma = 0.2 % FS (experiment)

# The simulated experiment of fig. 3.7: sinusoids plus sawtooth on both motors, tau_ext = 0.
# tau1 = m + c, tau2 = m - c: the co-contraction c (offset, sine and sawtooth: `stiffness`) sets
# the stiffness, the common part m (two sines: `motion`) moves the link.
experiment:
  duration_s: 10.0
  internal_step_s: 1.0e-4
  sample_time_s: 1.0e-3
  encoder_bits: 14
  torque_noise_fraction: 0.002
  seed: 7
  tau1:
    motion:
      sines:
        - {amplitude_Nm: 0.05, frequency_Hz: 1.1}
        - {amplitude_Nm: 0.03, frequency_Hz: 2.3}
    stiffness:
      offset_Nm: 0.12
      sines:
        - {amplitude_Nm: 0.06, frequency_Hz: 0.3}
      sawtooth: {amplitude_Nm: 0.1, period_s: 2.5}
  tau2:
    motion:
      sines:
        - {amplitude_Nm: 0.05, frequency_Hz: 1.1}
        - {amplitude_Nm: 0.03, frequency_Hz: 2.3}
    stiffness:
      offset_Nm: -0.12
      sines:
        - {amplitude_Nm: -0.06, frequency_Hz: 0.3}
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

# The figure this experiment reproduces: fig. 3.7's mean relative errors.
thesis_figure: {id: fig3.7, stiffness_mre: 0.032, damping_mre: 0.047, inertia_mre: 0.088}

# `bioaware impedance search-regime --model agonist_antagonist`: the grid over what the thesis
# leaves open (docs/impedance.md, "The thesis regime"); every combination is a cell. The
# motion m and the co-contraction's mean and variation are scaled apart (MotorTorque).
regime_search:
  sample_time_s: [1.0e-3, 2.0e-4, 1.0e-4]
  duration_s: [10.0, 60.0]
  motion_scale: [1.0, 10.0]
  stiffness_mean_scale: [1.0, 40.0]
  stiffness_variation_scale: [0.0, 0.1, 1.0]
  sensors:  # encoder resolution with the torque sensors' noise, from the hard regime's to none
    - {encoder_bits: 14, torque_noise_fraction: 2.0e-3}
    - {encoder_bits: 20, torque_noise_fraction: 0.0}
    - {encoder_bits: 32, torque_noise_fraction: 0.0}
  discrete_model: [printed, corrected]
  angle_unit: [rad, deg]
  quick:  # the tests' grid
    duration_s: [3.0]
    sample_time_s: [1.0e-3, 2.0e-4]
    stiffness_variation_scale: [0.0, 1.0]

# Regimes (include/bioaware/impedance/regime.hpp): the experiment above is the "hard" one; each
# entry here replaces some of its settings. The thesis does not give its sample time, input
# amplitudes, sensors, discrete form, angle unit or run length: these values were chosen by
# `bioaware impedance search-regime --model agonist_antagonist` (docs/impedance.md).
# Of the 12 cells that reproduce fig. 3.7 (all at 60 s, motion x 10, co-contraction mean x 40,
# no torque noise, radians) this one keeps the co-contraction's full sine and sawtooth (the
# stiffness varies, as in fig. 3.7), the 1 ms step and (3.28)-(3.30) as printed.
regimes:
  thesis:
    sample_time_s: 1.0e-3
    duration_s: 60.0
    motion_scale: 10.0
    stiffness_mean_scale: 40.0
    stiffness_variation_scale: 1.0
    encoder_bits: 32
    torque_noise_fraction: 0.0
    discrete_model: printed
    angle_unit: rad

# When the combined observer (3.22)-(3.24) converges (docs/impedance.md): in the thesis regime,
# every start x link torque x angle unit; `figures` is the cell the report shows.
combined_conditions:
  start: [printed, 0.1, 0.3]          # x0 = 0 as printed, or every estimate (1 + e) x the truth
  tau_ext_amplitude_Nm: [0.0, 0.2]    # chosen: a third of the thesis regime's motion torque
  tau_ext_frequency_Hz: 0.7           # chosen: between the motion frequencies
  angle_unit: [rad, deg]
  figures: {start: 0.1, tau_ext_amplitude_Nm: 0.2, angle_unit: rad}
