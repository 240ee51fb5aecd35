name: bad
kick_zone:
  tol_y: 0.04
