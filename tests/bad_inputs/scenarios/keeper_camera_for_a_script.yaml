# bad input case (tests/bad_inputs/cases.txt)
keeper:
  policy: track_ball
  camera_rate_hz: 15
