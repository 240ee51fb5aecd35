name: profile_probability_above_one
kicker:
  profile: ../profiles/probability_above_one.yaml
