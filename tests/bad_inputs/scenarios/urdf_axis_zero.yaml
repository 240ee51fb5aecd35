# bad input case (tests/bad_inputs/cases.txt)
kicker: {urdf: ../urdf/axis_zero.urdf}
time_limit_s: 5  # short while the bug lets the episode run
