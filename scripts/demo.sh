#!/usr/bin/env bash
# The main job: install what is missing, build, and run Porter on the default scene (office).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/setup.sh
bash scripts/build.sh
scene="${1:-data/scenes/office.json}"
./build/cli/porter info "$scene"
