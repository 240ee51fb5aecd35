#!/usr/bin/env bash
# Quick start, command 2: set up, build, run the unit and integration tests through ctest,
# then the statistics gate (ctest label `stats`), which prints the outcome table.
#   SPOTKICK_SANITIZE=1 also builds the `asan` preset and runs the unit tests under it.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
./scripts/setup.sh
jobs="${SPOTKICK_JOBS:-$(nproc)}"
ctest --preset release -j "$jobs" -LE stats "$@"
if [ "${SPOTKICK_SANITIZE:-0}" = 1 ]; then
  SPOTKICK_PRESET=asan ./scripts/setup.sh
  ctest --preset asan -j "$jobs" -L unit
fi
ctest --preset release -L stats --verbose "$@" | grep -vE '^(UpdateCTestConfiguration|Test project|Constructing|Checking|Parse|Updating|Test timeout)' || {
  echo "test.sh: the statistics gate failed (see the table and FAILED lines above)" >&2
  exit 1
}
