keeper: {script: sway}
kicker: {urdf: ../../../assets/robot/kicker.urdf}
