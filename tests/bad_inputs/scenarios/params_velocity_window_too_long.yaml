name: params_velocity_window_too_long
kicker:
  params: ../params/velocity_window_too_long.yaml
