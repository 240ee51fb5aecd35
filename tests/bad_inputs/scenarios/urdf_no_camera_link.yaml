# bad input case (tests/bad_inputs/cases.txt)
kicker: {urdf: ../urdf/no_camera_link.urdf}
