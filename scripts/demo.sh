#!/usr/bin/env bash
# Quick start, command 1: set up, build, and run a few headless penalty episodes on the
# shipped default scenario, printing each outcome.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
./scripts/setup.sh
episodes="${1:-5}"
for seed in $(seq 1 "$episodes"); do
  ./build/release/app/spotkick run assets/scenarios/default.yaml --seed "$seed"
done
