name: profile_negative_sd
kicker:
  profile: ../profiles/negative_sd.yaml
