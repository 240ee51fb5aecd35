# The ball on the keeper's feet.
keeper: {script: static, y_m: 0}
ball: {spot: [4.35, 0]}
