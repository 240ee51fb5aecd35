# bad input case (tests/bad_inputs/cases.txt)
colors: ../colors/no_such_file.yaml
