#!/usr/bin/env bash
# Quick start, command 2: set up, build, check the formatting (scripts/check_format.sh) and
# the mutant catalogue's anchors, and run in turn
#   1. the unit, integration and bad-input tests through ctest (Release build), then
#      scripts/check_install.sh (install to a temporary prefix, build examples/custom_policies
#      against it with find_package, run it);
#   2. hardening: scripts/sanitize.sh (the clang `asan` preset: unit tests, integration
#      tests, bad-input corpus and short episodes under ASan + UBSan), then every libFuzzer
#      target for SPOTKICK_FUZZ_SECONDS (default 30) from its seed corpus (scripts/fuzz.sh all);
#   3. the statistics gate (ctest label `stats`): the outcome table, the sanity bands and the
#      regression baseline;
#   4. scripts/check_skips.sh: every skipped test is listed, and one that
#      tests/expected_skips.txt does not expect fails the run.
# SPOTKICK_QUICK=1 skips step 2 (for a fast local loop; CI refuses it). Extra arguments go
# to both ctest calls (e.g. -R Referee); a filter that matches no test is an error.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
./scripts/setup.sh
./scripts/check_format.sh
./scripts/mutants.sh --list >/dev/null  # every mutant's find text still occurs once
jobs="${SPOTKICK_JOBS:-$(nproc)}"
logs=build/test-logs
rm -rf "$logs"
mkdir -p "$logs"
ctest --preset release -j "$jobs" -LE stats --no-tests=error "$@" 2>&1 | tee "$logs/ctest.log"
# The installed library and the out-of-tree example built against it.
[ $# -gt 0 ] || ./scripts/check_install.sh
if [ "${SPOTKICK_QUICK:-0}" != 1 ]; then
  SPOTKICK_LOG_DIR="$logs" ./scripts/sanitize.sh
  # A fixed seed and an empty corpus each time, so a run does not depend on earlier runs
  # (how many inputs fit in the time still depends on the machine's speed).
  rm -rf build/fuzz-ci
  SPOTKICK_FUZZ_WORK=build/fuzz-ci ./scripts/fuzz.sh all "${SPOTKICK_FUZZ_SECONDS:-30}" -seed=1
fi
# The gate only when no filter was given (a filtered run is someone's quick loop).
if [ $# -eq 0 ]; then
  ctest --preset release -L stats --verbose --no-tests=error 2>&1 | tee "$logs/ctest_stats.log" |
    grep -vE '^(UpdateCTestConfiguration|Test project|Constructing|Checking|Parse|Updating|Test timeout)' || {
    echo "test.sh: the statistics gate failed (see the table and FAILED lines above)" >&2
    exit 1
  }
fi
./scripts/check_skips.sh "$logs"/*.log
