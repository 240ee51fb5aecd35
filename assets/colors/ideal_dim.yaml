# Colour classes for the dim lighting profile (ambient 0.22, diffuse 0.28, neutral 6500 K),
# tuned on frames rendered with the scene albedos of sim/episode/scene_draw.hpp. Same hue and
# saturation boxes as default.yaml; lower intensity bounds and a steeper formula (2).
# How the numbers were chosen: README.md in this folder.
a: 2.0                      # formula (2): keeper's unlit faces need a > 1.71, line a <= 2.24
lambda_table: [[20, 0.15], [40, 0.25], [80, 0.45], [160, 0.5], [320, 0.5],
               [640, 0.45], [1280, 0.4], [2560, 0.4], [5120, 0.35], [10240, 0.3]]
classes:
  - name: ball              # measured h 16..18, s 226..233, i 28..63
    kind: chromatic
    strict: {hue: [9, 28], sat_min: 180, int: [15, 255]}
    loose:  {hue: [4, 31], sat_min: 130, int: [8, 255]}
  - name: goal              # measured h 37..38, s 212..218, i 36..56
    kind: chromatic
    strict: {hue: [34, 48], sat_min: 170, int: [15, 255]}
    loose:  {hue: [32, 54], sat_min: 120, int: [8, 255]}
  - name: keeper            # measured h 164, s 219..222, i 21..31
    kind: chromatic
    strict: {hue: [156, 172], sat_min: 170, int: [12, 255]}
    loose:  {hue: [152, 180], sat_min: 120, int: [6, 255]}
  - name: field             # measured h 88, s 233, i 23
    kind: chromatic
    strict: {hue: [80, 96], sat_min: 180, int: [12, 255]}
    loose:  {hue: [72, 104], sat_min: 130, int: [6, 255]}
  - name: line              # measured s 0, i 53..114 (114 on the top faces)
    kind: achromatic        # the sky (s 22, i 153) is chromatic under a = 2 and never a line
    strict: {int: [80, 255], sat_max: 12}
    loose:  {int: [45, 255], sat_max: 16}
