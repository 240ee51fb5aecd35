name: profile_unknown_key
kicker:
  profile: ../profiles/unknown_key.yaml
