# A stripe width of NaN.
scene: {stripe_width_m: .nan}
