#!/usr/bin/env bash
# The hardening step of the test command (issue 8): builds the clang `asan` preset
# (AddressSanitizer + UndefinedBehaviorSanitizer, -fno-sanitize-recover=all, so the first
# finding fails the run), then under it runs the unit tests, the bad-input corpus (every
# malformed file must exit 2 without a sanitizer report) and four short episodes (sway,
# dive, track and no keeper), each checked for a decided outcome.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
jobs="${SPOTKICK_JOBS:-$(nproc)}"
SPOTKICK_PRESET=asan ./scripts/setup.sh
# Known leaks of third-party code, each explained in the file (urdfdom on a looped URDF).
export LSAN_OPTIONS="suppressions=$PWD/fuzz/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
# The unit binaries run directly, SPOTKICK_JOBS (default: the core count) at a time: under ctest, LeakSanitizer's tracer dies
# with signal 11 at exit in some tests that render through Mesa (clang 14; not seen when
# the same binary runs outside ctest).
unit=(vision sim robot behavior common)
pids=()
for t in "${unit[@]}"; do
  while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do sleep 0.2; done
  "build/asan/tests/$t/${t}_tests" >"build/asan/unit_$t.log" 2>&1 &
  pids+=($!)
done
failed=0
for i in "${!unit[@]}"; do
  if wait "${pids[$i]}"; then
    echo "asan unit ${unit[$i]}: $(grep -E '^\[  PASSED  \]' "build/asan/unit_${unit[$i]}.log")"
  else
    tail -40 "build/asan/unit_${unit[$i]}.log" >&2
    echo "sanitize.sh: ${unit[$i]}_tests FAILED under asan (build/asan/unit_${unit[$i]}.log)" >&2
    failed=1
  fi
done
[ "$failed" = 0 ] || exit 1
ctest --preset asan -j "$jobs" -L bad_inputs
for scenario in default keeper_dive keeper_track no_keeper; do
  out=$(build/asan/app/spotkick run "assets/scenarios/$scenario.yaml" --seed 1 --json)
  grep -Eq '"outcome": ?"(goal|save|miss|out|timeout)"' <<<"$out" || {
    echo "sanitize.sh: $scenario under asan gave no outcome: $out" >&2
    exit 1
  }
  echo "asan episode $scenario: $(grep -Eo '"outcome": ?"[a-z]+"' <<<"$out")"
done
