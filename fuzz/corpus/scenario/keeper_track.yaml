# The keeper follows the ball's y along its line, 0.3 s late, at most 0.3 m/s, with 5 cm noise.
keeper: {script: track_ball, reaction_delay_s: 0.3, max_speed_mps: 0.3, noise_m: 0.05}
