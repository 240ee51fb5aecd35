# bad input case: a keeper colour file without the ball
a: 1.41                     # formula (2)
lambda_table: [[20, 0.15], [40, 0.25], [80, 0.45], [160, 0.5], [320, 0.5], [640, 0.45], [1280, 0.4], [2560, 0.4], [5120, 0.35], [10240, 0.3]]
classes:
  - name: field
    kind: chromatic
    strict: {hue: [87, 89], sat_min: 0, int: [0, 255]}
    loose:  {hue: [86, 89], sat_min: 0, int: [0, 255]}
  - name: line
    kind: achromatic
    strict: {int: [122, 255], sat_max: 37}
    loose:  {int: [60, 255], sat_max: 45}
