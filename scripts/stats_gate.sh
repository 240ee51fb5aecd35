#!/usr/bin/env bash
# The CI statistics gate (ctest label `stats`): seeded episodes of every shipped scenario,
# their outcome table, then two checks:
#   - the sanity bands of assets/expectations.yaml (wide, physical: fail only when the whole
#     Wilson interval is on the wrong side);
#   - the regression baseline assets/gate_baseline.json: each scenario's goal rate (Fisher's
#     exact test), mean shot speed and mean time to shot (Welch) against the same episodes of
#     the baseline run; it prints the smallest goal-rate drop it detects with 95% power.
# Each run starts from an empty $OUT (results of an older build must not pass for this
# one's); SPOTKICK_GATE_RESUME=1 keeps it, so a re-run after an interruption only plays what
# is missing (CI refuses it).
#   scripts/stats_gate.sh SPOTKICK_BINARY [EPISODES] [OUT]
#   scripts/stats_gate.sh --rebaseline [SPOTKICK_BINARY]   rewrites the baseline (review the diff)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
baseline=assets/gate_baseline.json
gate_seed=2026
baseline_episodes=100
rebaseline=0
if [ "${1:-}" = --rebaseline ]; then
  rebaseline=1
  shift
  set -- "${1:-build/release/app/spotkick}" "$baseline_episodes" build/stats-rebaseline
fi
bin="$1"
episodes="${2:-${SPOTKICK_STATS_EPISODES:-$baseline_episodes}}"
out="${3:-build/stats-gate}"
jobs="${SPOTKICK_JOBS:-$(nproc)}"
scenarios=(assets/scenarios/*.yaml)
# Only the files the gate writes go (OUT may be a folder of the caller's).
[ "${SPOTKICK_GATE_RESUME:-0}" = 1 ] ||
  rm -f "$out/episodes.jsonl" "$out/shotmap.png" "$out/summary.csv" "$out/summary.json"
"$bin" batch "${scenarios[@]}" --episodes "$episodes" --jobs "$jobs" --seed "$gate_seed" --out "$out" >/dev/null
if [ "$rebaseline" = 1 ]; then
  "$bin" stats "$out/episodes.jsonl" --write-baseline "$baseline"
  git --no-pager diff --stat -- "$baseline" || true
  echo "stats_gate: review 'git diff $baseline' and commit it with the reason for the change" >&2
  exit 0
fi
compare=(--baseline "$baseline")
if [ "$episodes" != "$baseline_episodes" ]; then
  echo "stats_gate: $episodes episodes per scenario, the baseline has $baseline_episodes:" \
       "only the sanity bands are checked" >&2
  compare=()
fi
"$bin" stats "$out/episodes.jsonl" --expect assets/expectations.yaml --plot "$out/shotmap.png" "${compare[@]}"
