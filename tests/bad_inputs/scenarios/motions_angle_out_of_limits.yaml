# bad input case (tests/bad_inputs/cases.txt)
kicker: {motions: ../motions/angle_out_of_limits}
