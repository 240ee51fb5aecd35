name: profile_override_bad
profile:
  falls: {per_step: two}
