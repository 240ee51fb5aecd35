name: params_hysteresis_inverted
kicker:
  params: ../params/hysteresis_inverted.yaml
