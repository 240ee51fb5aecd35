name: params_foot_from_file
kicker:
  params: ../params/foot_from_file.yaml
