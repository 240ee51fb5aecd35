name: params_tol_moved
kicker:
  params: ../params/tol_moved.yaml
