#!/usr/bin/env bash
# The spotkick container image (Containerfile; docs/container.md), with podman:
#
#   scripts/image.sh base    make the local base image debian:12 when no registry is reachable:
#                            debootstrap --variant=minbase bookworm from this machine's Debian
#                            mirror, imported with podman import (skipped when debian:12 exists).
#                            Installs podman, runc and debootstrap first if one is missing.
#   scripts/image.sh build   build spotkick:<git describe> and spotkick:latest from a clean clone
#                            of HEAD (not the working tree, not its build/), --pull=never on the
#                            local base; prints the image size and the build time.
#   scripts/image.sh test    inside the image: one episode (run --json) and a two-shard batch into
#                            a bind-mounted folder, shard 0 as a Kubernetes indexed Job
#                            (JOB_COMPLETION_INDEX with --shards) and shard 1 as a Slurm array task
#                            (SLURM_ARRAY_TASK_ID/COUNT), merged with spotkick stats; each output
#                            must equal the host build's (build/release/app/spotkick, same
#                            arguments) byte for byte once wall times (wall_s) are dropped.
#
# Container runtime: build and test first try podman's default runtime (podman run --rm
# debian:12 true). Where it cannot start a container (on these VMs crun fails: root cannot raise
# the open-files and process limits, and the cgroup layout is hybrid; runc fails on the limits
# alone), they fall back to runc with the default ulimits pinned to this shell's hard limits
# (ulimit -Hn; ulimit -Hu capped at kernel.pid_max), written to a containers.conf that
# CONTAINERS_CONF points at (build/container/containers.conf), and say so.
#
# Variables: SPOTKICK_IMAGE (test: the image, default spotkick:latest), SPOTKICK_JOBS (build:
# compile jobs, default nproc; test: the batches' --jobs, default 2), SPOTKICK_IMAGE_EPISODES
# (test: the batch size, default 8), SPOTKICK_HOST_BIN (test: the host build, default
# build/release/app/spotkick), SPOTKICK_DEBIAN_MIRROR (base: the mirror, default the one in
# /etc/apt/sources.list or sources.list.d).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
base_image=debian:12
conf_file="$root/build/container/containers.conf"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
podman_build_extra=()

say() { echo "image: $*" >&2; }
die() {
  say "$*"
  exit 1
}

usage() {
  sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | sed '$d; s/^# \{0,1\}//' >&2
  exit 2
}

install_tools() {
  local missing=() p
  for p in podman runc debootstrap; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    say "installing ${missing[*]}"
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
  fi
}

# The first URI of an enabled `deb` source for SUITE, in one-line (.list) or deb822 (.sources)
# format; nothing when there is none.
source_uri() {
  local suite=$1 f
  for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
    [ -f "$f" ] || continue
    awk -v suite="$suite" '$1 == "deb" {
        i = 2
        if ($i ~ /^\[/) { while (i < NF && $i !~ /\]$/) i++; i++ }   # [ options ]
        if ($(i + 1) == suite || $(i + 1) == suite "/") { print $i; exit }
      }' "$f"
  done
  for f in /etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] || continue
    awk -v suite="$suite" 'BEGIN { RS = ""; FS = "\n" }
      {
        types = ""; uris = ""; suites = ""; enabled = "yes"
        for (i = 1; i <= NF; i++) {
          if ($i ~ /^#/) continue
          split($i, kv, ":[ \t]*")
          key = tolower(kv[1]); val = substr($i, length(kv[1]) + 2); sub(/^[ \t]+/, "", val)
          if (key == "types") types = val
          else if (key == "uris") uris = val
          else if (key == "suites") suites = val
          else if (key == "enabled") enabled = tolower(val)
        }
        if (enabled == "no" || (" " types " ") !~ / deb /) next
        if ((" " suites " ") ~ (" " suite " ")) { split(uris, u, /[ \t]+/); print u[1]; exit }
      }' "$f"
  done
}

cmd_base() {
  install_tools
  if podman image exists "$base_image"; then
    say "$base_image exists ($(podman image inspect --format '{{.Id}}' "$base_image" | cut -c1-12)): nothing to do"
    return
  fi
  local mirror security start dir
  mirror=${SPOTKICK_DEBIAN_MIRROR:-$(source_uri bookworm | head -n1)}
  mirror=${mirror:-http://deb.debian.org/debian}
  security=$(source_uri bookworm-security | head -n1)
  say "debootstrap --variant=minbase bookworm from $mirror"
  start=$(date +%s)
  dir=$(mktemp -d /var/tmp/spotkick-base.XXXXXX)
  # shellcheck disable=SC2064  # expand $dir now
  trap "$SUDO rm -rf '$dir'" EXIT
  $SUDO debootstrap --variant=minbase bookworm "$dir" "$mirror" >&2
  # The image's apt sources: the same mirror (with bookworm-updates) and, where this machine
  # has one, its security mirror.
  $SUDO rm -f "$dir/etc/apt/sources.list"
  {
    printf 'Types: deb\nURIs: %s\nSuites: bookworm bookworm-updates\nComponents: main\n' "$mirror"
    printf 'Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg\n'
    if [ -n "$security" ]; then
      printf '\nTypes: deb\nURIs: %s\nSuites: bookworm-security\nComponents: main\n' "$security"
      printf 'Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg\n'
    fi
  } | $SUDO tee "$dir/etc/apt/sources.list.d/debian.sources" >/dev/null
  $SUDO rm -rf "$dir"/var/cache/apt/archives/*.deb "$dir"/var/lib/apt/lists/*
  $SUDO tar -C "$dir" -c . | podman import --change 'CMD ["bash"]' - "$base_image" >/dev/null
  say "$base_image imported ($(podman image inspect --format '{{.Size}}' "$base_image" |
    numfmt --to=iec)) in $(($(date +%s) - start)) s"
  $SUDO rm -rf "$dir"
  trap - EXIT
}

# Sets up a runtime that can start containers (see the header); fails when none can.
ensure_runtime() {
  podman image exists "$base_image" || die "no $base_image image: run scripts/image.sh base first"
  local err
  err=$(mktemp)
  if podman run --rm --pull=never "$base_image" true 2>"$err"; then
    rm -f "$err"
    return
  fi
  say "podman's default runtime cannot start a container here:"
  sed 's/^/  /' "$err" | tail -n 3 >&2
  # The hard limits; nproc no higher than kernel.pid_max, because podman (containers/common)
  # lowers its own process limit to pid_max at start, and runc cannot raise it back.
  local hn hu pid_max
  hn=$(ulimit -Hn) hu=$(ulimit -Hu) pid_max=$(cat /proc/sys/kernel/pid_max)
  [ "$hn" != unlimited ] || hn=1048576
  if [ "$hu" = unlimited ] || [ "$hu" -gt "$pid_max" ]; then hu=$pid_max; fi
  mkdir -p "$(dirname "$conf_file")"
  cat >"$conf_file" <<EOF
# Written by scripts/image.sh: podman's default runtime could not start a container on this
# machine, so runc, with the default ulimits pinned to the hard limits (ulimit -Hn; ulimit -Hu
# capped at kernel.pid_max, the limit podman gives itself).
[containers]
default_ulimits = ["nofile=$hn:$hn", "nproc=$hu:$hu"]

[engine]
runtime = "runc"
EOF
  export CONTAINERS_CONF=$conf_file
  podman_build_extra=(--runtime runc --ulimit "nofile=$hn:$hn" --ulimit "nproc=$hu:$hu")
  if ! podman run --rm --pull=never "$base_image" true 2>"$err"; then
    sed 's/^/  /' "$err" >&2
    rm -f "$err"
    die "runc with nofile=$hn, nproc=$hu cannot start a container either"
  fi
  rm -f "$err"
  say "falling back to runc with nofile=$hn:$hn nproc=$hu:$hu (CONTAINERS_CONF=$conf_file)"
}

cmd_build() {
  command -v podman >/dev/null || die "no podman: run scripts/image.sh base first"
  ensure_runtime
  local tmp rev describe containerfile start secs size
  tmp=$(mktemp -d /var/tmp/spotkick-image.XXXXXX)
  # shellcheck disable=SC2064
  trap "rm -rf '$tmp'" EXIT
  rev=$(git -C "$root" rev-parse HEAD)
  git clone --quiet --no-checkout "$root" "$tmp/src"
  git -C "$tmp/src" checkout --quiet "$rev"
  describe=$(git -C "$tmp/src" describe --always --dirty --tags)
  containerfile="$tmp/src/Containerfile"
  if [ ! -f "$containerfile" ]; then
    say "Containerfile is not committed: building HEAD with the working tree's Containerfile"
    containerfile="$root/Containerfile"
  elif ! git -C "$root" diff --quiet HEAD -- Containerfile .containerignore; then
    say "note: the working tree's Containerfile/.containerignore differ from HEAD's; building HEAD's"
  fi
  say "building spotkick:$describe from a clean clone of $rev"
  start=$(date +%s)
  podman build --pull=never "${podman_build_extra[@]}" \
    --build-arg SPOTKICK_JOBS="${SPOTKICK_JOBS:-$(nproc)}" --build-arg REVISION="$rev" \
    -t "spotkick:$describe" -t spotkick:latest -f "$containerfile" "$tmp/src" >&2
  secs=$(($(date +%s) - start))
  size=$(podman image inspect --format '{{.Size}}' spotkick:latest)
  say "spotkick:$describe (spotkick:latest): $(numfmt --to=si --suffix=B "$size") ($size bytes)," \
    "built in $((secs / 60)) min $((secs % 60)) s"
}

# Each file given, JSON or JSON lines, with every wall_s dropped and the provenance's git
# describe replaced by GIT (reported apart: the host binary is often built from a dirty tree),
# lines sorted (shards' workers finish in any order), printed compactly.
normalise() {
  python3 - "$@" <<'PY'
import json, sys
def strip(o):
    if isinstance(o, dict):
        return {k: ("GIT" if k == "git" else strip(v)) for k, v in o.items() if k != "wall_s"}
    if isinstance(o, list):
        return [strip(v) for v in o]
    return o
for path in sys.argv[1:]:
    text = open(path).read()
    try:
        docs = [json.loads(text)]
    except json.JSONDecodeError:
        docs = [json.loads(line) for line in text.splitlines() if line.strip()]
    for line in sorted(json.dumps(strip(d), separators=(",", ":")) for d in docs):
        print(line)
PY
}

cmd_test() {
  command -v podman >/dev/null || die "no podman: run scripts/image.sh base first"
  local image=${SPOTKICK_IMAGE:-spotkick:latest}
  local host=${SPOTKICK_HOST_BIN:-$root/build/release/app/spotkick}
  # Two workers per shard: episodes.jsonl's lines then come in the order the workers finish,
  # which the comparison sorts away and spotkick stats no longer depends on (it sums in
  # episode order).
  local n=${SPOTKICK_IMAGE_EPISODES:-8} jobs=${SPOTKICK_JOBS:-2}
  [ -x "$host" ] || die "no host build at $host: run ./scripts/setup.sh"
  ensure_runtime
  podman image exists "$image" || die "no image $image: run scripts/image.sh build"
  local tmp
  tmp=$(mktemp -d /var/tmp/spotkick-image-test.XXXXXX)
  # shellcheck disable=SC2064  # files written by the container's user: podman unshare when rootless
  trap "rm -rf '$tmp' 2>/dev/null || podman unshare rm -rf '$tmp'" EXIT
  mkdir -p "$tmp/ctr" "$tmp/host"
  chmod 0777 "$tmp/ctr" # the image runs as a non-root user (uid 1000)

  local in_assets=/opt/spotkick/share/spotkick/assets scenario=scenarios/no_keeper.yaml
  local batch_args=(--episodes "$n" --jobs "$jobs" --seed 7)
  local ctr=(podman run --rm --pull=never -v "$tmp/ctr:/work")
  local host_env=(env -u SLURM_ARRAY_TASK_ID -u SLURM_ARRAY_TASK_COUNT -u SLURM_ARRAY_TASK_MIN
    -u SLURM_ARRAY_TASK_STEP -u JOB_COMPLETION_INDEX -u SPOTKICK_ASSETS)

  say "test: spotkick run $scenario --seed 7 --json"
  "${ctr[@]}" "$image" run "$in_assets/$scenario" --seed 7 --json >"$tmp/ctr/run.json"
  (cd "$root" && "${host_env[@]}" "$host" run "assets/$scenario" --seed 7 --json) >"$tmp/host/run.json"

  say "test: shard 0 of 2 as a Kubernetes indexed Job, shard 1 as a Slurm array task ($n episodes)"
  "${ctr[@]}" -e JOB_COMPLETION_INDEX=0 "$image" \
    batch "$in_assets/$scenario" "${batch_args[@]}" --shards 2 --out shard-0 >/dev/null
  "${ctr[@]}" -e SLURM_ARRAY_TASK_ID=1 -e SLURM_ARRAY_TASK_COUNT=2 "$image" \
    batch "$in_assets/$scenario" "${batch_args[@]}" --out shard-1 >/dev/null
  "${ctr[@]}" "$image" stats shard-0/episodes.jsonl shard-1/episodes.jsonl --json >"$tmp/ctr/stats.json"
  (
    cd "$root"
    "${host_env[@]}" JOB_COMPLETION_INDEX=0 "$host" \
      batch "assets/$scenario" "${batch_args[@]}" --shards 2 --out "$tmp/host/shard-0" >/dev/null
    "${host_env[@]}" SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_TASK_COUNT=2 "$host" \
      batch "assets/$scenario" "${batch_args[@]}" --out "$tmp/host/shard-1" >/dev/null
    "${host_env[@]}" "$host" stats "$tmp/host/shard-0/episodes.jsonl" \
      "$tmp/host/shard-1/episodes.jsonl" --json >"$tmp/host/stats.json"
  )

  local f failed=0 git_ctr git_host
  for f in run.json shard-0/episodes.jsonl shard-1/episodes.jsonl shard-0/summary.json \
    shard-1/summary.json stats.json; do
    if diff -u --label "host/$f" --label "image/$f" <(normalise "$tmp/host/$f") \
      <(normalise "$tmp/ctr/$f") >"$tmp/diff" 2>&1; then
      say "  $f: same as the host build's"
    else
      say "  $f: DIFFERS from the host build's:"
      head -n 40 "$tmp/diff" >&2
      failed=1
    fi
  done
  for f in shard-0/summary.csv shard-1/summary.csv; do
    if cmp -s "$tmp/host/$f" "$tmp/ctr/$f"; then
      say "  $f: same as the host build's"
    else
      say "  $f: DIFFERS from the host build's:"
      diff -u "$tmp/host/$f" "$tmp/ctr/$f" | head -n 20 >&2 || true
      failed=1
    fi
  done
  local git_of='import json, sys; print(json.load(open(sys.argv[1]))["provenance"]["no_keeper"]["git"])'
  git_host=$(python3 -c "$git_of" "$tmp/host/shard-0/summary.json")
  git_ctr=$(python3 -c "$git_of" "$tmp/ctr/shard-0/summary.json")
  [ "$git_host" = "$git_ctr" ] ||
    say "note: the host build is of $git_host, the image of $git_ctr (git describe not compared)"
  [ "$failed" -eq 0 ] || die "test: the image's results differ from the host build's"
  say "test: passed (run, 2 shards, merged stats: the host build's results, wall_s aside)"
}

case "${1:-}" in
  base) cmd_base ;;
  build) cmd_build ;;
  test) cmd_test ;;
  *) usage ;;
esac
