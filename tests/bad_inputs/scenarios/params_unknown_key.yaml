name: params_unknown_key
kicker:
  params: ../params/unknown_key.yaml
