# The 36-axis sensorized object of thesis ch. 6 (fig. 6.1): a cube whose six faces each carry
# a 6-axis sensing element of six strain gauges (36 gauges). The thesis gives no gauge
# sensitivities, cross-talk or noise levels; the values below are assumptions, chosen as
# stated on each line, so that the simulation shows the effects the thesis reports.
cube_side_m: 0.046          # thesis 6.3 / fig. 6.20: a face is a 46 x 46 mm square
patch_thickness_m: 0.002    # assumed: the flat patch of fig. 6.20 stands 2 mm above the face
patches:                    # fig. 6.2: patches that turn the object into a sphere or an ellipsoid
  sphere_radius_m: 0.045    # assumed: a sphere about the cube's centre enclosing its corners (39.8 mm)
  ellipsoid_semi_axes_m: [0.042, 0.045, 0.052]  # assumed: an ellipsoid enclosing the corners
flange_face: 6              # thesis 6.1.2 / 6.1.3: "supposing to fix the flange on face 6"
gauge:
  counts_per_N: 500.0       # assumed 16-bit ADC: full-scale force (20 N) -> 10000 counts
  counts_per_Nm: 20000.0    # assumed: full-scale torque (0.5 N·m) -> 10000 counts
  self_coupling: 0.25       # assumed: gauges are not aligned with the wrench axes (random mixing)
  cross_talk: 0.08          # assumed: a wrench on one face reaches the gauges of the others at
                            # up to 8 % of their own gain -- the "coupling phenomena" of 6.1.1.1
  noise_counts: 2.0         # assumed: 2 counts rms per gauge (2e-4 of full scale)
  offset_counts_max: 800.0  # assumed: unloaded bridge offsets, uniform in +-800 counts
full_scale:                 # assumed per-face ranges (the thesis plots forces within +-20 N)
  force_N: 20.0
  torque_Nm: 0.5
reference:                  # the ATI Delta of the calibration rig (thesis fig. 6.3), datasheet
  noise_N: 0.03125          #   resolution of the Delta SI-165-15: 1/32 N (ATI datasheet)
  noise_Nm: 0.00189         #   and 1/528 N·m (ATI datasheet)
seed: 2012                  # the random draw of the gauge response (reproducible)
