device: fyd-sim
ft_sensor: none
vsa: none
seed: 3
