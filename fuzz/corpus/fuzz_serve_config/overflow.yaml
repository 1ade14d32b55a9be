device: fyd2-board
rate_hz: 1e999
serial: {port: x}
