# bad input case (tests/bad_inputs/cases.txt)
kicker: {urdf: ../urdf/origin_huge.urdf}
