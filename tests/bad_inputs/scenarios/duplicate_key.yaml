# bad input case (tests/bad_inputs/cases.txt)
time_limit_s: 30
time_limit_s: 40000
