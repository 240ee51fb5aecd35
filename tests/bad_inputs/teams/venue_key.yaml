name: a
keeper: {script: sway}
lighting: {profile: dim}
