# Made by spotkick calibrate from 180 labelled images
#   assets/scenarios/default.yaml (60 frames)
#   assets/scenarios/spot_light.yaml (60 frames)
#   assets/scenarios/keeper_track.yaml (60 frames)
# classes and lambda table from assets/colors/default.yaml; boxes hold 0.950000 (strict) and 0.998000 (loose) of each class's pixels.
a: 1.07                     # formula (2)
lambda_table: [[20, 0.15], [40, 0.25], [80, 0.45], [160, 0.5], [320, 0.5], [640, 0.45], [1280, 0.4], [2560, 0.4], [5120, 0.35], [10240, 0.3]]
classes:
  - name: ball
    kind: chromatic
    strict: {hue: [17, 19], sat_min: 205, int: [45, 255]}
    loose:  {hue: [16, 20], sat_min: 0, int: [0, 255]}
  - name: goal
    kind: chromatic
    strict: {hue: [37, 41], sat_min: 207, int: [59, 255]}
    loose:  {hue: [36, 43], sat_min: 0, int: [0, 255]}
  - name: keeper
    kind: chromatic
    strict: {hue: [163, 164], sat_min: 219, int: [0, 255]}
    loose:  {hue: [162, 165], sat_min: 175, int: [0, 255]}
  - name: field
    kind: chromatic
    strict: {hue: [88, 89], sat_min: 205, int: [0, 255]}
    loose:  {hue: [87, 89], sat_min: 0, int: [0, 255]}
  - name: line
    kind: achromatic
    strict: {int: [121, 255], sat_max: 54}
    loose:  {int: [66, 255], sat_max: 59}
