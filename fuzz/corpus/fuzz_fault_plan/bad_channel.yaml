faults: [{kind: nan, channel: force_N, start_s: 0}]
