# bad input case (tests/bad_inputs/cases.txt): the box-figure size keys are gone
keeper: {script: static, width_m: 0.4}
