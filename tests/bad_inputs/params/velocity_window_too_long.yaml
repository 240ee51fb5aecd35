belief:
  keeper_window_s: 0.5
  keeper_velocity_window_s: 1.0
