# The agent goalkeeper: it sees through its own head camera (the scenario's camera model at
# 30 Hz, the paper's vision with a colour file calibrated on its own camera's frames), tracks
# the ball with its own filter and decides with its own automaton (assets/behavior/keeper.yaml):
# on the bisector before the kick, then track, block or dive, and get up. Nothing of the
# true world reaches it (docs/design.md, The agent keeper).
keeper:
  policy: agent
  camera_rate_hz: 30
  colors: {realistic: ../colors/keeper.yaml, ideal: ../colors/ideal_keeper.yaml}
