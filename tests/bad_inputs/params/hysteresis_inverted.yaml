symbolizer:
  near_m: 0.6
  near_exit_m: 0.5
