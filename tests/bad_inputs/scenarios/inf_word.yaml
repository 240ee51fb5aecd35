# bad input case (tests/bad_inputs/cases.txt)
time_limit_s: inf
