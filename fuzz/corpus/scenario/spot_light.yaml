# A spot light on the penalty mark: light falls off to half toward 4 m away.
lighting: {profile: spot}
keeper: {script: static, y_m: 0.0}
