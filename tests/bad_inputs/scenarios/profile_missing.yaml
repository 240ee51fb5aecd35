name: profile_missing
kicker: {profile: ../profiles/no_such_file.yaml}
