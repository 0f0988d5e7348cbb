#!/usr/bin/env bash
# Installs the Node tools of scripts/package.json (Khronos' glTF validator) into scripts/node_modules, which is
# git-ignored. Idempotent: does nothing when the installed versions match the lock file. Called by setup.sh
# after the Debian packages (nodejs, npm) are in place.
set -euo pipefail
dir="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
if ! command -v npm >/dev/null 2>&1; then
  echo "porter setup: npm not found; install the Debian packages nodejs and npm" >&2
  exit 1
fi
# npm records what it installed here; matching the lock file means nothing to do.
if [ -f "$dir/node_modules/.package-lock.json" ] && [ -f "$dir/node_modules/gltf-validator/package.json" ] &&
   [ "$dir/node_modules/.package-lock.json" -nt "$dir/package-lock.json" ]; then
  exit 0
fi
echo "porter setup: installing the Node tools of scripts/package.json"
# ci: exactly the locked versions.
npm ci --prefix "$dir" --no-audit --no-fund --loglevel=error
