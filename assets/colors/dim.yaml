# Made by spotkick calibrate from 60 labelled images
#   assets/scenarios/dim_light.yaml (60 frames)
# classes and lambda table from assets/colors/dim.yaml; boxes hold 0.950000 (strict) and 0.998000 (loose) of each class's pixels.
a: 1.16                     # formula (2)
lambda_table: [[20, 0.15], [40, 0.25], [80, 0.45], [160, 0.5], [320, 0.5], [640, 0.45], [1280, 0.4], [2560, 0.4], [5120, 0.35], [10240, 0.3]]
classes:
  - name: ball
    kind: chromatic
    strict: {hue: [17, 20], sat_min: 210, int: [42, 255]}
    loose:  {hue: [15, 21], sat_min: 0, int: [0, 255]}
  - name: goal
    kind: chromatic
    strict: {hue: [36, 42], sat_min: 207, int: [64, 255]}
    loose:  {hue: [34, 43], sat_min: 0, int: [0, 255]}
  - name: keeper
    kind: chromatic
    strict: {hue: [163, 165], sat_min: 215, int: [0, 255]}
    loose:  {hue: [162, 165], sat_min: 0, int: [0, 255]}
  - name: field
    kind: chromatic
    strict: {hue: [87, 89], sat_min: 210, int: [0, 255]}
    loose:  {hue: [87, 90], sat_min: 0, int: [0, 255]}
  - name: line
    kind: achromatic
    strict: {int: [123, 255], sat_max: 55}
    loose:  {int: [67, 255], sat_max: 60}
