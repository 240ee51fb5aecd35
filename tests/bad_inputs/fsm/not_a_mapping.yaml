# bad input case (tests/bad_inputs/cases.txt)
- q0
- q1
