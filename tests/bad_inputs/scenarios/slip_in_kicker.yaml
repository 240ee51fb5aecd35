name: slip_in_kicker
kicker: {slip_sigma: 0.1}
