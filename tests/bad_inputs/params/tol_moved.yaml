kick:
  tol_y_m: 0.02
