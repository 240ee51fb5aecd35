# bad input case (tests/bad_inputs/cases.txt)
kicker: {urdf: ../urdf/limit_nan.urdf}
