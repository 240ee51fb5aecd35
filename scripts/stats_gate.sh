#!/usr/bin/env bash
# The CI statistics gate (ctest label `stats`): seeded episodes of every shipped scenario,
# their outcome table, and the bounds of assets/expectations.yaml. Each run starts from an
# empty $OUT (results of an older build must not pass for this one's); SPOTKICK_GATE_RESUME=1
# keeps it, so a re-run after an interruption only plays what is missing.
#   scripts/stats_gate.sh SPOTKICK_BINARY [EPISODES] [OUT]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bin="$1"
episodes="${2:-${SPOTKICK_STATS_EPISODES:-100}}"
out="${3:-build/stats-gate}"
jobs="${SPOTKICK_JOBS:-$(nproc)}"
scenarios=(assets/scenarios/*.yaml)
# Only the files the gate writes go (OUT may be a folder of the caller's).
[ "${SPOTKICK_GATE_RESUME:-0}" = 1 ] ||
  rm -f "$out/episodes.jsonl" "$out/shotmap.png" "$out/summary.csv" "$out/summary.json"
"$bin" batch "${scenarios[@]}" --episodes "$episodes" --jobs "$jobs" --seed 2026 --out "$out" >/dev/null
"$bin" stats "$out/episodes.jsonl" --expect assets/expectations.yaml --plot "$out/shotmap.png"
