name: params_missing
kicker:
  params: ../params/no_such_file.yaml
