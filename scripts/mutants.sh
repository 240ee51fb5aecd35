#!/usr/bin/env bash
# The mutation audit (not part of the test command: it takes tens of minutes). Run it before
# closing an issue that touches a module; its kill rate goes in the README.
#   scripts/mutants.sh [--only REGEX] [--list]     (see scripts/mutants/README.md)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
exec python3 scripts/mutants.py "$@"
