#!/usr/bin/env bash
# Quick start, command 2: set up, build, and run in turn
#   1. the unit, integration and bad-input tests through ctest (Release build);
#   2. hardening (issue 8): scripts/sanitize.sh (the clang `asan` preset: unit tests,
#      bad-input corpus and short episodes under ASan + UBSan), then every libFuzzer target
#      for SPOTKICK_FUZZ_SECONDS (default 30) from its seed corpus (scripts/fuzz.sh all);
#   3. the statistics gate (ctest label `stats`), which prints the outcome table.
# SPOTKICK_QUICK=1 skips step 2 (for a fast local loop; CI runs everything).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
./scripts/setup.sh
jobs="${SPOTKICK_JOBS:-$(nproc)}"
ctest --preset release -j "$jobs" -LE stats "$@"
if [ "${SPOTKICK_QUICK:-0}" != 1 ]; then
  ./scripts/sanitize.sh
  # A fixed seed and an empty corpus each time, so a run does not depend on earlier runs
  # (how many inputs fit in the time still depends on the machine's speed).
  rm -rf build/fuzz-ci
  SPOTKICK_FUZZ_WORK=build/fuzz-ci ./scripts/fuzz.sh all "${SPOTKICK_FUZZ_SECONDS:-30}" -seed=1
fi
ctest --preset release -L stats --verbose "$@" | grep -vE '^(UpdateCTestConfiguration|Test project|Constructing|Checking|Parse|Updating|Test timeout)' || {
  echo "test.sh: the statistics gate failed (see the table and FAILED lines above)" >&2
  exit 1
}
