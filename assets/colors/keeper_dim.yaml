# Made by spotkick calibrate from 60 labelled images
#   assets/scenarios/keeper_agent_dim.yaml (60 frames)
# classes and lambda table from assets/colors/keeper_dim.yaml; boxes hold 0.950000 (strict) and 0.998000 (loose) of each class's pixels.
a: 2.11                     # formula (2)
lambda_table: [[20, 0.15], [40, 0.25], [80, 0.45], [160, 0.5], [320, 0.5], [640, 0.45], [1280, 0.4], [2560, 0.4], [5120, 0.35], [10240, 0.3]]
classes:
  - name: ball
    kind: chromatic
    strict: {hue: [15, 19], sat_min: 15, int: [0, 255]}
    loose:  {hue: [13, 20], sat_min: 0, int: [0, 255]}
  - name: field
    kind: chromatic
    strict: {hue: [87, 89], sat_min: 58, int: [0, 255]}
    loose:  {hue: [86, 90], sat_min: 58, int: [0, 255]}
  - name: line
    kind: achromatic
    strict: {int: [60, 255], sat_max: 44}
    loose:  {int: [52, 255], sat_max: 52}
