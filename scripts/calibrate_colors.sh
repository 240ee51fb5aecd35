#!/usr/bin/env bash
# Remakes the shipped colour files with spotkick calibrate, from labelled frames of the
# shipped scenarios' episodes through their (realistic) head camera:
#   assets/colors/default.yaml  uniform, spot and sway-keeper scenarios (neutral light)
#   assets/colors/dim.yaml      the dim scenario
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
mv assets/colors/default.yaml.new assets/colors/default.yaml
mv assets/colors/dim.yaml.new assets/colors/dim.yaml
