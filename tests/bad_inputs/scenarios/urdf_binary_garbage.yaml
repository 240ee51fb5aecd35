# bad input case (tests/bad_inputs/cases.txt)
kicker: {urdf: ../urdf/binary_garbage.urdf}
