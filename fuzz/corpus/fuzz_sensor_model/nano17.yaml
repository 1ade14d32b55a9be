# ATI Nano17 (calibration SI-25-0.25) carrying the flat patch of fig. 6.20 (thesis 6.3).
# Ranges and resolutions from ATI's Nano17 datasheet; the patch height is an assumption.
range:
  force_xy_N: 25.0          # ATI datasheet, SI-25-0.25
  force_z_N: 35.0           # ATI datasheet, SI-25-0.25
  torque_Nm: 0.25           # ATI datasheet, SI-25-0.25 (250 N·mm)
resolution:                 # ATI datasheet, SI-25-0.25 (DAQ system): 1/160 N, 1/32 N·mm
  force_N: 0.00625
  torque_Nm: 0.00003125
patch_height_m: 0.010       # assumed: patch surface 10 mm above the sensor origin
