# The ball 0.4 m to the kicker's right of the penalty mark; the kicker starts on the mark's line.
ball: {spot: [3.0, -0.4]}
kicker: {start: [2.0, 0.0, 0]}
keeper: {script: static, y_m: 0.0}
