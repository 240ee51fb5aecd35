# The agent goalkeeper (keeper_agent.yaml) with a camera of half the rate, 15 Hz (a slower
# camera or a keeper whose vision cannot keep up): it sees the shot in half as many frames,
# each one frame period late.
keeper:
  policy: agent
  camera_rate_hz: 15
  colors: {realistic: ../colors/keeper.yaml, ideal: ../colors/ideal_keeper.yaml}
