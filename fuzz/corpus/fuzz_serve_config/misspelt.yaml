devise: fyd-sim
