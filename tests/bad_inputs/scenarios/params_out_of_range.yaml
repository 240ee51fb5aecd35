name: params_out_of_range
kicker:
  params: ../params/out_of_range.yaml
