name: params_section_not_map
kicker:
  params: ../params/section_not_map.yaml
