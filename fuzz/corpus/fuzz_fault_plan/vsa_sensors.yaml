# A fault plan for the simulated VSA's sensors (include/bioaware/core/fault_plan.hpp,
# docs/faults.md): channels are the impedance log's columns. Times in s, magnitudes in the
# channel's SI unit (rad, N m). The values are the fault matrix's (src/faults/impedance_faults.cpp),
# spread over one 10 s run; they are test choices, not measurements.
seed: 11
faults:
  - {kind: drop, start_s: 1.0, duration_s: 0.5, probability: 0.5}
  - {kind: freeze, channel: q_rad, start_s: 2.0, duration_s: 0.2}
  - {kind: spike, channel: q_rad, start_s: 3.0, duration_s: 0.5, magnitude: 0.1, probability: 0.02}
  - {kind: nan, channel: tau_spring_Nm, start_s: 4.0, duration_s: 0.3}
  - {kind: delay, channel: q_rad, start_s: 5.0, duration_s: 0.5, magnitude: 0.02}
  - {kind: disconnect, start_s: 6.0, duration_s: 0.3}
  - {kind: clock_jump, start_s: 7.0, magnitude: -0.25}
