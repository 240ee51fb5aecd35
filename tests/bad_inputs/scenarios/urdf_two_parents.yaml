# bad input case (tests/bad_inputs/cases.txt)
kicker: {urdf: ../urdf/two_parents.urdf}
