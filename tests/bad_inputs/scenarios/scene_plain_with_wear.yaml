# The look is plain (the ideal camera) but a realistic look key is given.
camera: {model: ideal}
scene: {line_wear: 0.3}
