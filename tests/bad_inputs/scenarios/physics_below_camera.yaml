# bad input case (tests/bad_inputs/cases.txt)
physics: {rate_hz: 100}
camera: {rate_hz: 200, exposure_max_ms: 2, readout_ms: 2}
