symbolizer:
  near_m: 0.55
  far_m: 2.0
