#!/usr/bin/env bash
# The GPU check: builds (when needed) and runs bench_render and bench_episode on the
# machine's EGL device platform (NVIDIA's driver), prints the renderer string and the
# figures next to their targets: a 640x480 head-camera frame <= 0.2 ms with the read-back,
# an episode >= 300x real time. Written to run unchanged the moment an NVIDIA GPU is
# available; on a machine without one it says so and exits 3 after running on llvmpipe
# (the figures are then llvmpipe's, for comparison).
#
#   scripts/gpu_check.sh [BUILD_DIR]      (default build/release; SPOTKICK_SKIP_BUILD=1: use as is)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
build="${1:-build/release}"

if [ "${SPOTKICK_SKIP_BUILD:-0}" != 1 ]; then
  if [ "$build" = build/release ] && ! [ -x "$build/bench/bench_render" ]; then
    ./scripts/setup.sh
  fi
  cmake --build "$build" --target bench_render bench_episode
fi

command -v nvidia-smi >/dev/null && nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader || true

out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
"$build/bench/bench_render" --benchmark_filter='RenderFrame/|RenderEpisodeScene/|Empty|ReadPixels' \
  --benchmark_format=json --benchmark_out="$out/render.json" --benchmark_out_format=json >/dev/null
# The batches' progress lines go to a log, shown only when the benchmark fails.
"$build/bench/bench_episode" --benchmark_format=json --benchmark_out="$out/episode.json" \
  --benchmark_out_format=json >/dev/null 2>"$out/episode.log" || { cat "$out/episode.log" >&2; exit 1; }

python3 - "$out/render.json" "$out/episode.json" <<'PY'
import json, sys
render, episode = (json.load(open(p)) for p in sys.argv[1:3])
ctx = render["context"]
platform, renderer = ctx.get("egl_platform", "?"), ctx.get("gl_renderer", "?")
print(f"EGL platform: {platform}\nGL renderer:  {renderer}")
med = {}  # median where repetitions ran, else the single run
for b in render["benchmarks"]:
    name = b["name"]
    if b.get("aggregate_name") not in (None, "median"):
        continue
    name = name.replace("_median", "")
    med[name] = b["real_time"]
for name, t in sorted(med.items()):
    print(f"  {name:58s} {t:8.3f} ms")
frame = med.get("BM_RenderEpisodeScene/640/480/repeats:7/real_time")
if frame is not None:
    print(f"640x480 episode-scene frame: {frame:.3f} ms (target <= 0.2 ms; empty frame "
          f"{med.get('BM_RenderEmpty/640/480/real_time', float('nan')):.3f} ms)")
for b in episode["benchmarks"]:
    if b["name"].startswith("BM_Episode"):
        print(f"episode real-time factor: {b['real_time_factor']:.1f} (target >= 300), "
              f"render {b['ms_per_tick_render']:.3f} ms per tick")
    if b["name"].startswith("BM_Batch"):
        print(f"  {b['name']}: {b['episodes_per_s']:.2f} episodes/s")
if platform != "device":
    print("gpu_check: no EGL device platform (no NVIDIA GPU or driver): figures above are "
          f"{renderer}'s", file=sys.stderr)
    sys.exit(3)
PY
