# bad input case (tests/bad_inputs/cases.txt)
kicker: {urdf: ../urdf/joint_missing_child.urdf}
