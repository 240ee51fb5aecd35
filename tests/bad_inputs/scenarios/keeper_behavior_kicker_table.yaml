# bad input case (tests/bad_inputs/cases.txt): the kicker's table given to the keeper
keeper: {policy: agent, behavior: ../../../assets/behavior/paper.yaml}
