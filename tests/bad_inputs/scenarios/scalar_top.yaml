# bad input case (tests/bad_inputs/cases.txt)
just a string
