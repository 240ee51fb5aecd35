# The default penalty: ball on the penalty mark, kicker 1 m behind it facing the goal,
# keeper swaying on the goal line. Every key is optional; see README.md in this folder.
name: default
keeper: {script: sway, amplitude_m: 0.5, period_s: 5.0}
