#!/usr/bin/env bash
# Quick start, command 2: set up, build, and run the whole test suite through ctest.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
./scripts/setup.sh
ctest --preset release -j "${SPOTKICK_JOBS:-$(nproc)}" "$@"
