name: params_wrong_type
kicker:
  params: ../params/wrong_type.yaml
