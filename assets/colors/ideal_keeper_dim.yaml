# Made by spotkick calibrate from 60 labelled images
#   build/calibrate/keeper_agent_dim_ideal.yaml (60 frames)
# classes and lambda table from assets/colors/ideal_keeper_dim.yaml; boxes hold 0.950000 (strict) and 0.998000 (loose) of each class's pixels.
a: 0.97                     # formula (2)
lambda_table: [[20, 0.15], [40, 0.25], [80, 0.45], [160, 0.5], [320, 0.5], [640, 0.45], [1280, 0.4], [2560, 0.4], [5120, 0.35], [10240, 0.3]]
classes:
  - name: ball
    kind: chromatic
    strict: {hue: [17, 17], sat_min: 0, int: [0, 255]}
    loose:  {hue: [16, 18], sat_min: 0, int: [0, 255]}
  - name: field
    kind: chromatic
    strict: {hue: [88, 88], sat_min: 0, int: [0, 255]}
    loose:  {hue: [88, 88], sat_min: 0, int: [0, 255]}
  - name: line
    kind: achromatic
    strict: {int: [0, 255], sat_max: 0}
    loose:  {int: [0, 255], sat_max: 0}
