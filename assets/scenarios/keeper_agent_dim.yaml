# The agent goalkeeper (keeper_agent.yaml) under the dim light of dim_light.yaml: both robots
# see through colour files calibrated for it.
lighting: {profile: dim}
colors: {realistic: ../colors/dim.yaml, ideal: ../colors/ideal_dim.yaml}
keeper:
  policy: agent
  camera_rate_hz: 30
  colors: {realistic: ../colors/keeper_dim.yaml, ideal: ../colors/ideal_keeper_dim.yaml}
