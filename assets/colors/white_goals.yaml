# Made by spotkick calibrate from 60 labelled images
#   assets/scenarios/white_goals.yaml (60 frames)
# classes and lambda table from assets/colors/white_goals.yaml; boxes hold 0.950000 (strict) and 0.998000 (loose) of each class's pixels.
# goal and line share a colour (--same-colour): neither box is cut away from the other's pixels.
a: 1.16                     # formula (2)
lambda_table: [[20, 0.15], [40, 0.25], [80, 0.45], [160, 0.5], [320, 0.5], [640, 0.45], [1280, 0.4], [2560, 0.4], [5120, 0.35], [10240, 0.3]]
classes:
  - name: ball
    kind: chromatic
    strict: {hue: [17, 19], sat_min: 202, int: [44, 255]}
    loose:  {hue: [16, 20], sat_min: 0, int: [0, 255]}
  - name: goal
    kind: achromatic
    strict: {int: [134, 255], sat_max: 9}
    loose:  {int: [79, 255], sat_max: 39}
  - name: keeper
    kind: chromatic
    strict: {hue: [163, 164], sat_min: 219, int: [0, 255]}
    loose:  {hue: [162, 165], sat_min: 164, int: [0, 255]}
  - name: field
    kind: chromatic
    strict: {hue: [88, 89], sat_min: 217, int: [0, 255]}
    loose:  {hue: [87, 89], sat_min: 0, int: [0, 255]}
  - name: line
    kind: achromatic
    strict: {int: [134, 255], sat_max: 51}
    loose:  {int: [64, 255], sat_max: 58}
