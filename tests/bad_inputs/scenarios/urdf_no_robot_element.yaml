# bad input case (tests/bad_inputs/cases.txt)
kicker: {urdf: ../urdf/no_robot_element.urdf}
