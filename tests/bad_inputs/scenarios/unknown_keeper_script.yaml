# bad input case (tests/bad_inputs/cases.txt)
keeper: {script: teleport}
