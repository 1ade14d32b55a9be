ft_sensor: netft
netft: {host: 192.168.1.1, counts_per_force: 1000000, timeout_ms: 50, sphere_centre_mm: [0, 0, 10]}
