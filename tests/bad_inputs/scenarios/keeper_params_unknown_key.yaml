# bad input case (tests/bad_inputs/cases.txt)
keeper: {policy: agent, params: ../params/keeper_unknown_key.yaml}
