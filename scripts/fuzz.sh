#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/) in the clang `asan` preset's tree (build/asan: every
# object has ASan, UBSan and coverage hooks) and runs them for a while.
#
#   scripts/fuzz.sh TARGET SECONDS [libFuzzer flags...]   one target, e.g. scenario 600
#   scripts/fuzz.sh all SECONDS                           every target, one per core at a time (CI: all 30)
#   scripts/fuzz.sh list                                  the target names
#
# Targets: scenario color_spec motion automaton urdf vision (binaries fuzz_<name>).
# Seeds come from fuzz/corpus/<name>/ (read only); inputs that add coverage collect in
# build/fuzz/corpus/<name>/, crashes in build/fuzz/crashes/<name>/ (SPOTKICK_FUZZ_WORK
# moves both). Reproduce a crash with
#   build/asan/fuzz/fuzz_<name> build/fuzz/crashes/<name>/crash-...
# Exit status: 0 when every target ran its time without a crash, 1 otherwise.
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
build=$root/build/asan
work=${SPOTKICK_FUZZ_WORK:-$root/build/fuzz}  # corpora and crashes, kept between runs
targets=(scenario color_spec motion automaton urdf vision)

usage() { sed -n '2,14p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
[[ $# -ge 1 ]] || usage
what=$1
if [[ $what == list ]]; then printf '%s\n' "${targets[@]}"; exit 0; fi
[[ $# -ge 2 && $2 =~ ^[0-9]+$ ]] || usage
seconds=$2
shift 2
if [[ $what != all ]] && ! printf '%s\n' "${targets[@]}" | grep -qx "$what"; then
  echo "fuzz.sh: unknown target '$what' (${targets[*]}, all)" >&2
  exit 2
fi

command -v clang++ >/dev/null || {
  echo "fuzz.sh: clang++ not found (Debian: apt-get install clang libclang-rt-14-dev)" >&2
  exit 2
}

(cd "$root" && cmake --preset asan >/dev/null)
if [[ $what == all ]]; then run=("${targets[@]}"); else run=("$what"); fi
cmake --build "$build" --target "${run[@]/#/fuzz_}" >&2

bin_dir=$build/fuzz  # add_subdirectory(fuzz): the targets land in build/asan/fuzz/
# Known leaks of third-party code (each explained in the file).
export LSAN_OPTIONS="suppressions=$root/fuzz/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
# One fuzzer per core at a time (each is single-threaded; SPOTKICK_JOBS sets how many), each
# into its own log, printed in target order once all have run.
jobs=${SPOTKICK_JOBS:-$(nproc)}
logs=$work/logs
mkdir -p "$logs"
run_one() {
  local t=$1
  shift
  local corpus=$work/corpus/$t crashes=$work/crashes/$t max_len=4096
  mkdir -p "$corpus" "$crashes"
  local dict=()
  [[ -f $root/fuzz/$t.dict ]] && dict=(-dict="$root/fuzz/$t.dict")
  case $t in
    motion | urdf) max_len=20000 ;;
  esac
  echo "== fuzz_$t for ${seconds}s"
  "$bin_dir/fuzz_$t" -max_total_time="$seconds" -max_len="$max_len" -timeout=10 \
    -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$crashes/" "${dict[@]}" "$@" \
    "$corpus" "$root/fuzz/corpus/$t"
}
pids=()
for t in "${run[@]}"; do
  while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do sleep 0.2; done
  run_one "$t" "$@" >"$logs/fuzz_$t.log" 2>&1 &
  pids+=($!)
done
status=0
for i in "${!run[@]}"; do
  t=${run[$i]}
  if wait "${pids[$i]}"; then
    cat "$logs/fuzz_$t.log" >&2
  else
    cat "$logs/fuzz_$t.log" >&2
    echo "fuzz.sh: fuzz_$t FAILED; reproducers in $work/crashes/$t/" >&2
    status=1
  fi
done
exit $status
