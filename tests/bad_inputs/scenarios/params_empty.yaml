name: params_empty
kicker:
  params: ../params/empty.yaml
