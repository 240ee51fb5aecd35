# bad input case (tests/bad_inputs/cases.txt)
physics: {rate_hz: 100}
camera: {rate_hz: 200}
