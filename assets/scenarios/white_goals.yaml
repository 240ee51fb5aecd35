# Today's Humanoid League goals: white, the lines' colour (the paper's were yellow), with
# the colour file calibrated for them (assets/colors/white_goals.yaml). Otherwise the
# default penalty: the keeper sways on the goal line.
scene: {goals: white}
keeper: {script: sway, amplitude_m: 0.5, period_s: 5.0}
