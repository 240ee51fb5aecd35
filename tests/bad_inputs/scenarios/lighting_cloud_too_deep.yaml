# bad input case (tests/bad_inputs/cases.txt)
lighting: {cloud: {at_s: 2, depth: 1.5}}
