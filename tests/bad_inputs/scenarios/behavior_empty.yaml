# bad input case (tests/bad_inputs/cases.txt)
behavior: ../fsm/empty.yaml
