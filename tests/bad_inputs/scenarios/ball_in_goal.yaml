# The ball on the goal line (its back half in the goal): no penalty.
keeper: {script: none}
ball: {spot: [4.45, 0.2]}
