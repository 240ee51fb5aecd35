#!/usr/bin/env bash
# Remakes the shipped colour files with spotkick calibrate, from labelled frames of the
# shipped scenarios' episodes through their (realistic) head camera:
#   assets/colors/default.yaml  uniform, spot and sway-keeper scenarios (neutral light)
#   assets/colors/dim.yaml      the dim scenario
#   assets/colors/white_goals.yaml        the white-goal scenario (goals the lines' colour)
#   assets/colors/ideal_white_goals.yaml  the same through the ideal camera (plain look)
#   assets/colors/keeper.yaml, keeper_dim.yaml, ideal_keeper.yaml, ideal_keeper_dim.yaml  the
#     agent keeper's camera
# (ideal.yaml and ideal_dim.yaml, the first version's hand-tuned files, are kept as they are.)
# Run after changing the camera, the lighting or the scene's colours; then rebaseline the
# gate (scripts/stats_gate.sh --rebaseline), since every percept may change.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bin=build/release/app/spotkick
frames="${SPOTKICK_CALIBRATE_FRAMES:-60}"
"$bin" calibrate --colors assets/colors/default.yaml --frames "$frames" \
  --scenario assets/scenarios/default.yaml --scenario assets/scenarios/spot_light.yaml \
  --scenario assets/scenarios/keeper_track.yaml \
  --out assets/colors/default.yaml.new --force
"$bin" calibrate --colors assets/colors/dim.yaml --frames "$frames" \
  --scenario assets/scenarios/dim_light.yaml --out assets/colors/dim.yaml.new --force
# White goals: the goal class is achromatic (white, as the lines) in these two files, which
# are their own base (kinds and class order come from the base).
"$bin" calibrate --colors assets/colors/white_goals.yaml --frames "$frames" \
  --scenario assets/scenarios/white_goals.yaml --same-colour goal,line --out assets/colors/white_goals.yaml.new --force
# The ideal camera's white goals: the same scenario with the ideal camera (and its plain look).
work=build/calibrate
mkdir -p "$work"
{ echo "name: white_goals_ideal"; echo "camera: {model: ideal}"; grep -v '^#' assets/scenarios/white_goals.yaml; } >"$work/white_goals_ideal.yaml"
"$bin" calibrate --colors assets/colors/ideal_white_goals.yaml --frames "$frames" \
  --scenario "$work/white_goals_ideal.yaml" --same-colour goal,line --out assets/colors/ideal_white_goals.yaml.new --force
# The agent keeper's camera (--view keeper: frames of its own head camera, which looks at the
# ball's shaded side from the goal): ball, field and line only, each file its own base.
"$bin" calibrate --colors assets/colors/keeper.yaml --frames "$frames" --view keeper \
  --scenario assets/scenarios/keeper_agent.yaml --out assets/colors/keeper.yaml.new --force
"$bin" calibrate --colors assets/colors/keeper_dim.yaml --frames "$frames" --view keeper \
  --scenario assets/scenarios/keeper_agent_dim.yaml --out assets/colors/keeper_dim.yaml.new --force
{ echo "name: keeper_agent_ideal"; echo "camera: {model: ideal}"
  grep -v '^#' assets/scenarios/keeper_agent.yaml | sed 's|\.\./colors/|../../assets/colors/|g'; } >"$work/keeper_agent_ideal.yaml"
"$bin" calibrate --colors assets/colors/ideal_keeper.yaml --frames "$frames" --view keeper \
  --scenario "$work/keeper_agent_ideal.yaml" --out assets/colors/ideal_keeper.yaml.new --force
{ echo "name: keeper_agent_dim_ideal"; echo "camera: {model: ideal}"
  grep -v '^#' assets/scenarios/keeper_agent_dim.yaml | sed 's|\.\./colors/|../../assets/colors/|g'; } >"$work/keeper_agent_dim_ideal.yaml"
"$bin" calibrate --colors assets/colors/ideal_keeper_dim.yaml --frames "$frames" --view keeper \
  --scenario "$work/keeper_agent_dim_ideal.yaml" --out assets/colors/ideal_keeper_dim.yaml.new --force
for f in default dim white_goals ideal_white_goals keeper keeper_dim ideal_keeper ideal_keeper_dim; do
  mv "assets/colors/$f.yaml.new" "assets/colors/$f.yaml"
done
