# FYD (thesis ch. 4): characterization per crown position, the table 4.1 specimens, the
# crown drive and the camera thresholds. Lengths in mm in this file, SI inside.

specimens:
  # Table 4.1: stiffness coefficient (N/cm in the thesis, here N/mm) and FYD crown position
  # (cm in the thesis, here mm). The CASR pressures are the discrete CASR display's (bar).
  names: [SS1, SS2, SS3, SS4, SS5]
  stiffness_N_per_mm: [0.067, 0.100, 0.118, 0.128, 0.171]
  crown_mm: [1.6, 4.1, 8.6, 14.4, 23.3]
  casr_pressure_bar: [0.35, 0.5, 0.6, 0.7, 0.8]

characterization:
  # Crown positions of fig. 4.7 (0..30 mm, 5 mm step). The thesis's figure carries no
  # numbers: ASSUMED, the stiffness at each step is the piecewise-linear interpolation of
  # table 4.1's five points (linear extrapolation beyond SS1 and SS5).
  crown_mm: [0, 5, 10, 15, 20, 25, 30]
  stiffness_N_per_mm: [0.0459, 0.1036, 0.1204, 0.1309, 0.1551, 0.1792, 0.2034]
  # F(A) is linear too (ch. 4.1.3). ASSUMED: the indenter (15 mm wood fingertip model,
  # ch. 4.1.3) touches a spherical cap A = 2 pi R delta, so F(A) slope = stiffness / (2 pi R).
  indenter_radius_mm: 7.5
  # Binarization thresholds of the thesis's method (red channel, 8-bit), ASSUMED: the
  # thesis calibrated them "heuristically"; brighter background when the fabric is stretched.
  threshold_crown_mm: [0, 15, 30]
  threshold_levels: [110, 118, 126]

camera:
  resolution_px: [320, 240]       # ch. 4.1 "Web camera section"
  frame_area_mm2: 1200.0          # A_c of (4.1): ASSUMED 40 x 30 mm seen from 30 mm below

crown_drive:
  # DC motor + screw + potentiometer (ch. 4.1, fig. 4.3): ASSUMED values of a small 12 V
  # gear motor (no part number in the thesis) driven by the Syren10 at +-supply.
  supply_V: 12.0
  resistance_ohm: 4.0
  torque_constant_N_m_per_A: 0.02
  rotor_inertia_kg_m2: 2.0e-6     # rotor: mechanical time constant J R / kt^2 = 20 ms
  gear_ratio: 30.0                # crown speed ~ 3 mm/s at 12 V
  viscous_N_m_s_per_rad: 2.0e-5
  screw_lead_mm: 1.0              # crown travel per motor turn
  travel_mm: [0.0, 30.0]
  potentiometer_noise_mm: 0.02    # through the DAQ's ADC
  potentiometer_quantum_mm: 0.0073   # 30 mm over 12 bits
  control_rate_hz: 1000.0
  deadband_mm: 0.1                # stop within this of the reference ...
  restart_mm: 0.25                # ... and start again only beyond this (coasting ~0.06 mm)
  vr_top_radius_mm: 30.0          # R of (4.2): the upper base of the FYD (60 mm diameter, ch. 4.1)

# The simulated FYD of the dashboard (`serve`, device fyd-sim): the sensors beside the crown.
# The thesis gives none of them for the FYD: ASSUMED the same as the FYD-2's (models/softness/fyd2.yaml).
simulation:
  load_cell_noise_N: 0.01         # as the FYD-2's load cell
  frame_rate_hz: 30.0             # as the FYD-2's web camera
  camera_latency_s: 0.1           # as the FYD-2's
  area_noise: 0.01                # relative, 1 sigma: as the FYD-2 simulator without rendering
