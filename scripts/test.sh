#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite; ctest's summary line comes last.
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/setup.sh || exit 1
bash scripts/build.sh "$@" || exit 1
log="$(mktemp)"
ctest --test-dir build --output-on-failure -j2 --timeout 900 2>&1 | tee "$log"
rc=${PIPESTATUS[0]}
summary="$(grep -E '[0-9]+% tests passed' "$log" | tail -n 1)"
rm -f "$log"
echo
echo "$summary"
exit "$rc"
