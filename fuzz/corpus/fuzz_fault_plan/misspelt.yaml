faults: [{kind: drop, start: 1}]
