device: fyd2-sim
realtime: {enabled: true, fifo_priority: 70, lock_memory: false, spin_us: 800}
