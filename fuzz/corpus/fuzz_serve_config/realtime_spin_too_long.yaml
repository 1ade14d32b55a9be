realtime: {spin_us: 1000}
