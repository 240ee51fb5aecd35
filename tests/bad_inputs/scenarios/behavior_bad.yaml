# bad input case (tests/bad_inputs/cases.txt)
behavior: ../fsm/unknown_state.yaml
