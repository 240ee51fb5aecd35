name: ""
keeper: {script: sway}
