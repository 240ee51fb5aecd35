# Turf contrasts that add up to black.
scene: {turf_grain: 0.6, turf_patches: 0.4}
