# FYD-2 (thesis ch. 5): the device model the simulator and the controllers use.
# Lengths in the file are in mm (field names say so); they are converted to SI on loading.
# Every value the thesis does not state is marked ASSUMED with the reason for its magnitude.

fabric:
  # (5.1) F = lambda * delta^2 at fixed motor positions. The thesis characterizes 10..80 deg
  # of equal motor rotation (ch. 5