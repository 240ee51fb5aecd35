name: params_int_fraction
kicker:
  params: ../params/int_fraction.yaml
