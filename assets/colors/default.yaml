# Colour classes for uniform, bright and spot light (light scale 0.75..1.3, any face from
# ambient-only to fully lit, neutral/warm/cool tint). How the numbers were chosen: README.md.
a: 1.5                      # formula (2); see README.md for why not 0.5
lambda_table: [[20, 0.15], [40, 0.25], [80, 0.45], [160, 0.5], [320, 0.5],
               [640, 0.45], [1280, 0.4], [2560, 0.4], [5120, 0.35], [10240, 0.3]]
classes:
  - name: ball              # orange, albedo (1.0, 0.45, 0.05): h 15..26, s 220..237
    kind: chromatic
    strict: {hue: [14, 26], sat_min: 200, int: [30, 255]}
    loose:  {hue: [8, 31], sat_min: 150, int: [12, 255]}
  - name: goal              # yellow, albedo (0.95, 0.85, 0.10): h 34..46, s 203..223
    kind: chromatic
    strict: {hue: [34, 46], sat_min: 190, int: [40, 255]}
    loose:  {hue: [32, 54], sat_min: 150, int: [16, 255]}
  - name: keeper            # blue, albedo (0.10, 0.25, 0.85): h 160..163, s 174..204
    kind: chromatic
    strict: {hue: [157, 167], sat_min: 165, int: [30, 255]}
    loose:  {hue: [150, 175], sat_min: 120, int: [12, 255]}
  - name: field             # green, albedo (0.10, 0.55, 0.15): h 86..92, s 144..174
    kind: chromatic
    strict: {hue: [84, 94], sat_min: 140, int: [30, 255]}
    loose:  {hue: [76, 102], sat_min: 100, int: [12, 255]}
  - name: line              # white, albedo 0.95: s 0..31
    kind: achromatic
    strict: {int: [120, 255], sat_max: 35}
    loose:  {int: [70, 255], sat_max: 60}
