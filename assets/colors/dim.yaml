# Made by spotkick calibrate from 60 labelled images
#   assets/scenarios/dim_light.yaml (60 frames)
# classes and lambda table from assets/colors/dim.yaml; boxes hold 0.950000 (strict) and 0.998000 (loose) of each class's pixels.
a: 1.34                     # formula (2)
lambda_table: [[20, 0.15], [40, 0.25], [80, 0.45], [160, 0.5], [320, 0.5], [640, 0.45], [1280, 0.4], [2560, 0.4], [5120, 0.35], [10240, 0.3]]
classes:
  - name: ball
    kind: chromatic
    strict: {hue: [15, 18], sat_min: 193, int: [0, 255]}
    loose:  {hue: [15, 20], sat_min: 18, int: [0, 255]}
  - name: goal
    kind: chromatic
    strict: {hue: [34, 40], sat_min: 202, int: [25, 255]}
    loose:  {hue: [32, 42], sat_min: 159, int: [0, 255]}
  - name: keeper
    kind: chromatic
    strict: {hue: [162, 165], sat_min: 210, int: [0, 255]}
    loose:  {hue: [161, 166], sat_min: 197, int: [0, 255]}
  - name: field
    kind: chromatic
    strict: {hue: [87, 89], sat_min: 8, int: [0, 255]}
    loose:  {hue: [86, 89], sat_min: 8, int: [0, 255]}
  - name: line
    kind: achromatic
    strict: {int: [101, 255], sat_max: 9}
    loose:  {int: [101, 255], sat_max: 10}
