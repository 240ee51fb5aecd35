# As paper, with the agent keeper: it sees through its own head camera, tracks the ball
# with its own filter and decides with its own automaton (assets/behavior/keeper.yaml).
# Against paper only the keeper differs: the pair the statistics gate ranks.
# Its colour files are calibrated for the uniform light; on a dim or spot-lit venue give
# it that light's files.
name: agent
behavior: ../behavior/paper.yaml
kicker: {params: ../behavior/params.yaml, profile: kidsize}
keeper:
  policy: agent
  camera_rate_hz: 30
  colors: {realistic: ../colors/keeper.yaml, ideal: ../colors/ideal_keeper.yaml}
