# bad input case (tests/bad_inputs/cases.txt)
keeper: {policy: agent, colors: ../colors/no_ball_class.yaml}
