# bad input case (tests/bad_inputs/cases.txt)
lighting: {profile: disco}
