kick: 0.15
