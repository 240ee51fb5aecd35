#!/usr/bin/env bash
# Installs the Debian 12 packages spotkick needs (only when one is missing), then configures
# and builds the Release preset. Sourced by demo.sh and test.sh; safe to re-run (fast when
# nothing changed).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

SPOTKICK_PACKAGES=(
  build-essential cmake ninja-build pkg-config
  libbullet-dev
  libegl-dev libgles-dev libegl-mesa0 libgl1-mesa-dri
  libopencv-dev libeigen3-dev liburdfdom-dev libyaml-cpp-dev
  nlohmann-json3-dev libcli11-dev libgtest-dev libbenchmark-dev
  libssl-dev  # SHA-256 (libcrypto) for the provenance of results
  libpng-dev libjpeg62-turbo-dev  # image files without OpenCV imgcodecs (start-up time)
  git python3  # git describe in the provenance; scripts/mutants.py
  clang libclang-rt-14-dev  # the asan preset and the libFuzzer targets
  clang-format-14  # scripts/check_format.sh (the committed .clang-format)
  ccache  # a compiler cache: a fresh clone of a built commit compiles in a minute
  pybind11-dev python3-dev python3-numpy python3-pytest  # the Python module and its tests
)

missing=()
for p in "${SPOTKICK_PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

preset="${SPOTKICK_PRESET:-release}"
# Always configure (quick when nothing changed): a tree left by an older preset (another
# compiler, other options) is brought up to date instead of being built as it was.
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset" -j "${SPOTKICK_JOBS:-$(nproc)}" >&2
