# FYD-2 (thesis ch. 5): the device model the simulator and the controllers use.
# Lengths in the file are in mm (field names say so); they are converted to SI on loading.
# Every value the thesis does not state is marked ASSUMED with the reason for its magnitude.

fabric:
  # (5.1) F = lambda * delta^2 at fixed motor positions. The thesis characterizes 10..80 deg
  # of equal motor rotation (ch. 5.2) but prints no lambda values: ASSUMED, chosen so that
  # (a) sigma_r = 1 N/mm (ch. 5.3.2) is reachable for delta >= 2.5 mm within the load
  # cell's 7.65 N, and (b) the silicone specimens' F(A) (fig. 5.8, 0.5-4.5 N, areas up to
  # ~250-300 mm^2 from the thesis's RMSE/RMSEP ratios) fall inside the characterized range.
  stretch_deg: [10, 20, 30, 40, 50, 60, 70, 80]
  lambda_N_per_mm2: [0.005, 0.009, 0.016, 0.028, 0.048, 0.080, 0.130, 0.200]
  # Fraction by which the real fabric differs from its characterization (0 = identical).
  plant_mismatch: 0.0

contact:
  finger_radius_mm: 7.0         # R_f, thesis ch. 5.3 (from [79])
  half_length_mm: 20.0          # l, half length of the tactile surface: ASSUMED (fig. 5.1 device ~ 50 mm wide)
  # The simulated device's real contact area is this factor times the model (5.5); its value
  # is the mean of table 5.1's C.F. column (1.5 2 1.5 2.6 3.2 5 6 4.8 -> 3.325).
  area_correction: 3.325
  # Table 5.1's C.F. column itself, per characterization curve (motor angle theta): the
  # factor the thesis fits between the measured area and (5.5) at each of its motor positions
  # (ch. 5.3.1, "different for each characterization curve"). Linear between the angles, held
  # at the ends. The plant follows it only in a regime that says `area_correction: by_theta`;
  # none does: with these specimens and lambda table it puts both specimens beyond the device's
  # reach (`softness search-regime --cf-sweep`, docs/softness.md "Device parameters").
  area_correction_by_theta:
    theta_deg: [10, 20, 30, 40, 50, 60, 70, 80]
    factor: [1.5, 2, 1.5, 2.6, 3.2, 5, 6, 4.8]

motors:
  # Maxon REmax with 256:1 gearhead, 3 W (thesis ch. 5.1). Output-side values, ASSUMED from the
  # order of magnitude of the Maxon catalogue for a 3 W REmax 17 with a 256:1 planetary head
  # (not checked against the exact part number): stall torque ~1 N m after gearing,
  # no-load output speed ~4 rad/s, reflected rotor + roller inertia ~6e-3 kg m^2.
  inertia_kg_m2: 0.006           # J_1 = J_2 = J of (5.2)
  damping_N_m_s_per_rad: 0.05    # c_1 = c_2 of (5.2)
  stall_torque_N_m: 1.0
  no_load_speed_rad_per_s: 4.0
  pulley_radius_mm: 10.0         # R of (5.2): ASSUMED
  # Nonlinear spring of (5.2): tension K (R (theta1 - theta2))^2. ASSUMED so the fabric
  # pulls ~20 N at full stretch (80 deg per motor).
  spring_K_N_per_m2: 25000.0
  # Position loop on the PSoC board (ch. 5.1), ASSUMED: PD at 1 kHz, ~20 Hz bandwidth.
  board_rate_hz: 1000.0
  position_kp_N_m_per_rad: 90.0
  position_kd_N_m_s_per_rad: 1.2
  encoder_bits: 12               # AS5045, thesis ch. 5.1
  stretch_min_deg: 10.0          # commands are clamped to the characterized range
  stretch_max_deg: 80.0
  max_stretch_rate_deg_per_s: 200.0

load_cell:
  # Phidgets CZL616C micro load cell 0-780 g (thesis ch. 5.1) -> 7.65 N.
  range_N: 7.65
  noise_std_N: 0.01              # ASSUMED: ~0.1% of range behind a 24-bit bridge ADC
  rate_hz: 1000.0
  silent_timeout_s: 0.05         # no sample for this long stops the device
  contact_force_N: 0.05          # chosen: 5 x noise_std_N; below it no finger touches, and the
                                 # shown indentation sqrt(F/lambda) (5.3) is 0, not noise (0-2.5 mm)

camera:
  # Kraun "Rainbow Compact" 1.3 MP webcam (ch. 5.1). Rate and latency ASSUMED typical of a
  # USB UVC webcam; measure a real one with `bioaware softness capture`. 30 fps is the top of a
  # 1.3 MP USB 2.0 webcam's modes; `softness search-regime --camera-sweep` shows 7.5-60 fps
  # (docs/softness.md): no rate brings figs. 5.9 and 5.10 into range together, so it stays.
  frame_rate_hz: 30.0
  latency_s: 0.1
  # In the simulator each frame is rendered (synthetic_frame.hpp) and segmented; a reduced
  # 320x240 rendering keeps the simulation fast (bench softness/area_1280x1024 times 1.3 MP).
  sim_width_px: 320
  sim_height_px: 240
  frame_area_mm2: 1600.0         # fabric seen by the camera, 30 mm beneath it: ASSUMED 46 x 35 mm
  noise_std_levels: 3.0          # sensor noise of the rendered frames, 8-bit levels: ASSUMED

finger:
  speed_mm_per_s: 30.0           # thesis ch. 5.3.3
  max_force_N: 4.5               # fig. 5.8 force range 0.5-4.5 N: the subject stops pressing there
  max_depth_mm: 25.0
  hold_s: 0.2                    # chosen: a short hold at the top of each press
  pause_s: 0.3                   # chosen: the finger rests above the fabric between presses

specimens:
  # Silicone specimens of fig. 5.8 as F = xi A^2. The thesis plots them without coefficients:
  # ASSUMED from its figures, area RMSE / RMSEP = 18.05 / 7.28% ~ 248 mm^2 (specimen 1) and
  # 45.1 / 15.1% ~ 299 mm^2 (specimen 2) as the areas at the top force 4.5 N.
  specimen1_xi_N_per_mm4: 7.3e-5
  specimen2_xi_N_per_mm4: 5.0e-5

control:
  stiffness_reference_N_per_mm: 1.0   # sigma_r, ch. 5.3.2
  # Samples where the reference is reachable (sigma_r / (2 lambda_max) = 2.5 mm) count
  # in the stiffness RMSE; the thesis also drops the "initial transitory phase".
  stiffness_eval_min_depth_mm: 3.0
  settle_s: 0.5
  fa_eval_force_N: [0.5, 4.5]
  # The thesis's PI loops (fig. 5.6). The thesis prints P and I only: no units, no loop rate,
  # no discrete form. Everything else below is a declared choice (docs/softness.md):
  #   error_unit:    N_per_mm | N_per_m | relative (stiffness); N_per_mm4 | N_per_m4 | relative (F(A))
  #   command_unit:  deg | rad, the unit of the stretch command the PI adds to
  #   discrete_form: incremental (u_k = u_{k-1} + P e + I S) | positional (u_k = u_0 + P e + I S)
  #   integral:      per_sample (S += e) | per_second (S += e Ts)
  thesis_stiffness:
    P: 1.0                       # thesis ch. 5.3.2
    I: 0.01
    error_unit: N_per_mm         # chosen: sigma in the thesis's N/mm
    command_unit: deg            # chosen: the motor positions are set in degrees on the board
    discrete_form: incremental   # chosen: the PI moves the motor position
    integral: per_sample
    rate_hz: 100.0               # ASSUMED Simulink fixed step of the thesis's loop
  thesis_fa:
    P: 5.0                       # thesis ch. 5.3.3
    I: 0.3
    # chosen: on xi in N/mm^4 (~1e-5) these gains would do nothing; relative to xi_r they act
    error_unit: relative
    command_unit: deg
    discrete_form: incremental
    integral: per_sample
    rate_hz: 100.0               # ASSUMED, as the stiffness loop
  # The improved controllers (ours).
  improved:
    rate_hz: 1000.0
    # Depth predicted this far ahead to cancel the motors' lag. The board's PD lags a ramp by
    # (kd + c)/kp = 14 ms, plus one load-cell and one control sample; the value is that
    # estimate rounded up after a sweep in simulation (15-25 ms all reach the goal).
    lead_s: 0.0175
    trim_gain_per_s: 1.0         # integral trim on the relative stiffness error
    trim_limit: 0.2              # chosen: the trim corrects the characterization by at most ~20 %
    kappa_gain: 0.3              # per frame, online area-correction estimate (F(A) loop)
    depth_rate_filter_s: 0.02    # chosen: smooths the 1 kHz load cell's noise in the depth rate

# Regimes of the FYD-2 experiments (docs/softness.md "Regimes"): the reading of
# the thesis's PI loops (its gains stay control's P and I: a regime that names them is refused)
# and the experiment's conditions the thesis does not print. `bioaware softness search-regime`
# runs the whole grid; its table is in docs/softness.md. The control block above is the
# device's default (softness track, the dashboard) and equals the hard regime's reading.
regimes:
  # The closest row of the search (smallest distance to figs. 5.7-5.10) where ours stays good.
  thesis:
    thesis_stiffness:
      error_unit: N_per_mm         # chosen: the thesis gives sigma in N/mm (ch. 5.3.2)
      command_unit: deg            # chosen: the board sets motor positions in degrees (AS5045 0.0875 deg, ch. 5.1)
      discrete_form: incremental   # chosen: "a PI control is used to move the motor positions" (ch. 5.3.2)
      integral: per_second         # chosen (search): Simulink's discrete integrator K T z/(z-1)
      rate_hz: 100.0               # chosen (search): a 10 ms Simulink fixed step
    thesis_fa:
      error_unit: relative         # chosen (search): on xi in N/mm^4 (~1e-5) P = 5 does nothing
      command_unit: deg
      discrete_form: incremental
      integral: per_second
      rate_hz: 100.0
      xi_pairing: exposure         # chosen (search): xi_a "each time" a frame comes (ch. 5.3.3), on the force at its exposure
    stiffness_finger_speed_mm_per_s: 5.0   # chosen (search): fig. 5.7 gives no speed; a slow press
    fa_finger_speed_mm_per_s: 30.0         # thesis ch. 5.3.3
    camera_latency_s: 0.033                # chosen (search): one frame at 30 fps
  # The regime before the regime search: where the thesis's PI reaches 0.47 N/mm and 3-4 % within +-25 %.
  hard:
    thesis_stiffness:
      error_unit: N_per_mm
      command_unit: deg
      discrete_form: incremental
      integral: per_sample
      rate_hz: 100.0
    thesis_fa:
      error_unit: relative
      command_unit: deg
      discrete_form: incremental
      integral: per_sample
      rate_hz: 100.0
      xi_pairing: latest
    stiffness_finger_speed_mm_per_s: 30.0  # the F(A) experiments' speed (ch. 5.3.3) for fig. 5.7 too
    fa_finger_speed_mm_per_s: 30.0
    camera_latency_s: 0.1                  # ASSUMED typical of a USB UVC webcam (camera.latency_s)
