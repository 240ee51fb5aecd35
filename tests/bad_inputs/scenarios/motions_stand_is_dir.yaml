# bad input case (tests/bad_inputs/cases.txt)
kicker: {motions: ../motions/stand_is_dir}
