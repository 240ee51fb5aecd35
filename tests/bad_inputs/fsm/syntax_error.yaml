# bad input case (tests/bad_inputs/cases.txt)
states: [{id: q0, name: find ball}
letters: []
