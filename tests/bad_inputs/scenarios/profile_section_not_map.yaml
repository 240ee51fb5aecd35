name: profile_section_not_map
kicker:
  profile: ../profiles/section_not_map.yaml
