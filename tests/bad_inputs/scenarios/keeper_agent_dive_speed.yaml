# bad input case (tests/bad_inputs/cases.txt)
keeper:
  policy: agent
  dive_speed_mps: 1.5
