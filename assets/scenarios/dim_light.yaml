# Dim venue light (half the default) with the colour file measured for it.
lighting: {profile: dim}
colors: {realistic: ../colors/dim.yaml, ideal: ../colors/ideal_dim.yaml}
keeper: {script: static, y_m: 0.0}
