device: fyd2-board
rate_hz: 100
serial: {port: /dev/ttyUSB0, baud: 115200, reply_timeout_ms: 20, attempts: 2, motor_zero_counts: [0, 4096]}
