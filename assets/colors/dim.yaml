# Colour classes for dim light (light scale 0.45..0.6). Same boxes as default.yaml, lower
# intensity bounds and a larger formula (2) slope. How the numbers were chosen: README.md.
a: 2.5                      # formula (2)
lambda_table: [[20, 0.15], [40, 0.25], [80, 0.45], [160, 0.5], [320, 0.5],
               [640, 0.45], [1280, 0.4], [2560, 0.4], [5120, 0.35], [10240, 0.3]]
classes:
  - name: ball              # h 15..19, s 222..237, i 23..77
    kind: chromatic
    strict: {hue: [13, 24], sat_min: 200, int: [18, 255]}
    loose:  {hue: [8, 31], sat_min: 150, int: [8, 255]}
  - name: goal              # h 34..42, s 208..223, i 29..97
    kind: chromatic
    strict: {hue: [33, 44], sat_min: 190, int: [22, 255]}
    loose:  {hue: [32, 54], sat_min: 150, int: [8, 255]}
  - name: keeper            # h 161..163, s 176..203, i 25..61
    kind: chromatic
    strict: {hue: [157, 167], sat_min: 165, int: [20, 255]}
    loose:  {hue: [150, 175], sat_min: 120, int: [8, 255]}
  - name: field
    kind: chromatic
    strict: {hue: [84, 94], sat_min: 140, int: [20, 255]}
    loose:  {hue: [76, 102], sat_min: 100, int: [8, 255]}
  - name: line              # i 44..129
    kind: achromatic
    strict: {int: [60, 255], sat_max: 35}
    loose:  {int: [35, 255], sat_max: 60}
