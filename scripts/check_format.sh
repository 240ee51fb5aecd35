#!/usr/bin/env bash
# Fails when a tracked C++ file differs from what clang-format-14 makes of it with the
# committed .clang-format (run first by the test command). To fix: scripts/check_format.sh --fix
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
fmt=clang-format-14
command -v "$fmt" >/dev/null || { echo "check_format: $fmt is not installed (scripts/setup.sh installs it)" >&2; exit 1; }
mapfile -t files < <(git ls-files '*.cpp' '*.hpp')
if [ "${1:-}" = --fix ]; then
  "$fmt" -i "${files[@]}"
  exit 0
fi
bad=()
for f in "${files[@]}"; do
  "$fmt" --dry-run -Werror "$f" >/dev/null 2>&1 || bad+=("$f")
done
if [ ${#bad[@]} -gt 0 ]; then
  printf 'check_format: not formatted with .clang-format: %s\n' "${bad[@]}" >&2
  echo "check_format: run scripts/check_format.sh --fix (and re-anchor scripts/mutants/*.txt if" \
    "./scripts/mutants.sh --list then complains)" >&2
  exit 1
fi
echo "check_format: ${#files[@]} files formatted"
