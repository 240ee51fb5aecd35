#!/usr/bin/env bash
# The hardening step of the test command (issue 8): builds the clang `asan` preset
# (AddressSanitizer + UndefinedBehaviorSanitizer, -fno-sanitize-recover=all, so the first
# finding fails the run), then under it runs the unit tests, the bad-input corpus (every
# malformed file must exit 2 without a sanitizer report) and a few short episodes, one per
# keeper kind, each checked for a decided outcome.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
jobs="${SPOTKICK_JOBS:-$(nproc)}"
SPOTKICK_PRESET=asan ./scripts/setup.sh
# Known leaks of third-party code, each explained in the file (urdfdom on a looped URDF).
export LSAN_OPTIONS="suppressions=$PWD/fuzz/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
ctest --preset asan -j "$jobs" -L 'unit|bad_inputs'
for scenario in default keeper_dive keeper_track no_keeper; do
  out=$(build/asan/app/spotkick run "assets/scenarios/$scenario.yaml" --seed 1 --json)
  echo "$out" | grep -Eq '"outcome": ?"(goal|save|miss|out|timeout)"' || {
    echo "sanitize.sh: $scenario under asan gave no outcome: $out" >&2
    exit 1
  }
  echo "asan episode $scenario: $(echo "$out" | grep -Eo '"outcome": ?"[a-z]+"')"
done
