# Colour classes for the uniform, bright and spot lighting profiles (neutral 6500 K light),
# tuned on frames rendered with the scene albedos of sim/episode/scene_draw.hpp. How the numbers
# were chosen: README.md in this folder.
a: 1.0                      # formula (2): field needs a > 0.96 (dark edge of a spot), line a <= 1.0
lambda_table: [[20, 0.15], [40, 0.25], [80, 0.45], [160, 0.5], [320, 0.5],
               [640, 0.45], [1280, 0.4], [2560, 0.4], [5120, 0.35], [10240, 0.3]]
classes:
  - name: ball              # orange (1.0, 0.45, 0.05): measured h 16..23, s 224..233, i 58..140
    kind: chromatic
    strict: {hue: [9, 28], sat_min: 180, int: [30, 255]}
    loose:  {hue: [4, 31], sat_min: 130, int: [15, 255]}
  - name: goal              # yellow (0.95, 0.85, 0.10): measured h 37..38 (42 clamped), s 212..218, i 70..147
    kind: chromatic
    strict: {hue: [34, 48], sat_min: 170, int: [35, 255]}
    loose:  {hue: [32, 54], sat_min: 120, int: [15, 255]}
  - name: keeper            # blue (0.05, 0.20, 0.90): measured h 163..164, s 219..223, i 44..83
    kind: chromatic
    strict: {hue: [156, 172], sat_min: 170, int: [25, 255]}
    loose:  {hue: [152, 180], sat_min: 120, int: [12, 255]}
  - name: field             # green (0.02, 0.50, 0.06): measured h 88, s 225..233, i 28..60
    kind: chromatic
    strict: {hue: [80, 96], sat_min: 180, int: [20, 255]}
    loose:  {hue: [72, 104], sat_min: 130, int: [12, 255]}
  - name: line              # white (0.95, 0.95, 0.95): measured s 0, i 127..255 (top faces)
    kind: achromatic        # sky (0.55, 0.60, 0.65) is s 22, i 153: kept out by sat_max
    strict: {int: [120, 255], sat_max: 12}
    loose:  {int: [90, 255], sat_max: 16}
