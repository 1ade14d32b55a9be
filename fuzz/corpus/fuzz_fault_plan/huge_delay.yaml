faults: [{kind: delay, start_s: 0, magnitude: 1e300}]
