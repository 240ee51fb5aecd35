# A keeper on the field but no keeper class in the colour file.
colors: ../colors/no_keeper_class.yaml
keeper: {script: static}
