#!/usr/bin/env bash
# The CI statistics gate (ctest label `stats`): seeded episodes of every shipped scenario in
# three blocks, their outcome tables, then two checks per block:
#   - kidsize: the shipped scenarios as they are (robot profile kidsize and the realistic
#     camera, their defaults), EPISODES per scenario (60: each costs about 5x an ideal-camera
#     episode on llvmpipe), baseline assets/gate_baseline.json; the agent keeper's scenarios
#     (keeper_agent*.yaml) apart:
#   - agent: those as they are, EPISODES / 2 (30) per scenario (each renders two cameras per
#     tick: twice a kidsize episode's cost), baseline assets/gate_baseline_agent.json;
#   - ideal: every shipped scenario with `--robot-profile ideal --camera ideal` (the bench's
#     original robot and camera: the first version's perfect world), 5/6 of EPISODES (50)
#     per scenario, baseline assets/gate_baseline_ideal.json;
#   - the sanity bands of assets/expectations.yaml (wide, physical: fail only when the whole
#     Wilson interval is on the wrong side; the ideal block has its own bands there);
#   - tournament: paper v agent (README, The statistics gate): ranked in the expected order
#     with intervals apart;
#   - the regression baseline: each scenario's goal rate (Fisher's exact test), mean shot
#     speed and mean time to shot (Welch) against the same episodes of the baseline run; it
#     prints the smallest goal-rate drop it detects with 95% power.
# Each run starts from an empty $OUT/<block> (results of an older build must not pass for
# this one's); SPOTKICK_GATE_RESUME=1 keeps them, so a re-run after an interruption only
# plays what is missing (CI refuses it).
#   scripts/stats_gate.sh SPOTKICK_BINARY [EPISODES] [OUT]
#   scripts/stats_gate.sh --rebaseline [SPOTKICK_BINARY]   rewrites both baselines (review the diff)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
gate_seed=2026
baseline_episodes=60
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
agent_scenarios=(assets/scenarios/keeper_agent*.yaml)
kidsize_scenarios=()
for f in "${scenarios[@]}"; do
  case "$f" in */keeper_agent*) ;; *) kidsize_scenarios+=("$f") ;; esac
done
status=0

# run_block NAME BASELINE EPISODES BASELINE_EPISODES SCENARIO... -- [batch options...]
run_block() {
  local name="$1" baseline="$2" n="$3" n_baseline="$4"
  shift 4
  local files=()
  while [ "$1" != -- ]; do
    files+=("$1")
    shift
  done
  shift
  local dir="$out/$name"
  # Only the files the gate writes go (OUT may be a folder of the caller's).
  [ "${SPOTKICK_GATE_RESUME:-0}" = 1 ] ||
    rm -f "$dir/episodes.jsonl" "$dir/shotmap.png" "$dir/summary.csv" "$dir/summary.json"
  echo "stats_gate: block $name, $n episodes per scenario" >&2
  "$bin" batch "${files[@]}" --episodes "$n" --jobs "$jobs" --seed "$gate_seed" --out "$dir" \
    "$@" >/dev/null
  if [ "$rebaseline" = 1 ]; then
    "$bin" stats "$dir/episodes.jsonl" --write-baseline "$baseline"
    git --no-pager diff --stat -- "$baseline" || true
    return 0
  fi
  local compare=(--baseline "$baseline")
  if [ "$n" != "$n_baseline" ]; then
    echo "stats_gate: $n episodes per scenario, the $name baseline has $n_baseline:" \
         "only the sanity bands are checked" >&2
    compare=()
  fi
  "$bin" stats "$dir/episodes.jsonl" --expect assets/expectations.yaml --plot "$dir/shotmap.png" \
    "${compare[@]}" || status=1
}

run_block kidsize assets/gate_baseline.json "$episodes" "$baseline_episodes" \
  "${kidsize_scenarios[@]}" --
run_block agent assets/gate_baseline_agent.json "$((episodes / 2))" "$((baseline_episodes / 2))" \
  "${agent_scenarios[@]}" --
run_block ideal assets/gate_baseline_ideal.json "$((episodes * 5 / 6))" "$((baseline_episodes * 5 / 6))" \
  "${scenarios[@]}" -- --robot-profile ideal --camera ideal
# The ranking check: a tournament of two shipped teams that differ in one thing, the keeper
# (paper: the scripted dive, which slides its feet at 1.2 m/s so that its lying body
# centres on the crossing; agent: the agent keeper, whose body falls where it stands; the
# same kicker), on the ideal camera (cheap frames), EPISODES / 3 (20) matches: paper must
# be rated above agent with their bootstrap 95% intervals apart. (ideal v paper, which
# differ in the kicker's body, do not rank the way a better robot should: README, The
# statistics gate, says why.)
better=paper
worse=agent
if [ "$rebaseline" = 0 ]; then
  matches=$((episodes / 3))
  tdir="$out/tournament"
  [ "${SPOTKICK_GATE_RESUME:-0}" = 1 ] || rm -rf "$tdir"
  echo "stats_gate: tournament $better v $worse, $matches matches" >&2
  "$bin" tournament "assets/teams/$worse.yaml" "assets/teams/$better.yaml" --camera ideal \
    --matches "$matches" --jobs "$jobs" --seed "$gate_seed" --out "$tdir" >/dev/null
  cat "$tdir/standings.csv"
  python3 - "$tdir/standings.json" "$better" "$worse" <<'PY' || status=1
import json, sys
teams = {t["name"]: t for t in json.load(open(sys.argv[1]))["teams"]}
b, w = sys.argv[2], sys.argv[3]
better, worse = teams[b], teams[w]
line = "%s %.0f [%.0f, %.0f], %s %.0f [%.0f, %.0f]" % (
    b, better["rating"], *better["rating_95"], w, worse["rating"], *worse["rating_95"])
if better["rating_95"][0] > worse["rating_95"][1]:
    print("stats_gate: ranking ok: " + line)
else:
    print("FAILED: %s is not rated above %s with intervals apart: " % (b, w) + line)
    sys.exit(1)
PY
fi
if [ "$rebaseline" = 1 ]; then
  echo "stats_gate: review 'git diff assets/gate_baseline*.json' and commit it with the reason" \
       "for the change" >&2
fi
exit "$status"
