#!/usr/bin/env bash
# Lists the tests that were skipped in the given logs (ctest's "(Skipped)" lines and
# GoogleTest's "[  SKIPPED ]" lines) and fails when one is not expected by
# tests/expected_skips.txt.
#   scripts/check_skips.sh LOG...
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
allow=tests/expected_skips.txt
skipped=$(
  {
    grep -hE '^[[:space:]]*[0-9]+ - .* \(Skipped\)$' "$@" | sed -E 's/^[[:space:]]*[0-9]+ - (.*) \(Skipped\)$/\1/' || true
    grep -hE '^\[  SKIPPED \] [^0-9]' "$@" | sed -E 's/^\[  SKIPPED \] ([^ ]+).*/\1/' || true
  } | sort -u
)
if [ -z "$skipped" ]; then
  echo "check_skips: no test was skipped"
  exit 0
fi
unexpected=0
while IFS= read -r name; do
  reason=""
  while IFS= read -r line; do
    case "$line" in '#'* | '') continue ;; esac
    pattern="${line%% | *}"
    if [[ "$name" =~ ^(${pattern})$ ]]; then reason="${line#* | }"; break; fi
  done <"$allow"
  if [ -n "$reason" ]; then
    echo "check_skips: skipped (expected $reason): $name"
  else
    echo "check_skips: UNEXPECTED skip: $name (add it to $allow with its reason, or fix it)" >&2
    unexpected=1
  fi
done <<<"$skipped"
exit "$unexpected"
