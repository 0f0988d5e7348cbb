#!/usr/bin/env bash
# The main job: install what is missing, build, then run Porter on the default scene (the office, §6.1): describe it,
# plan, animate and tune it (stages I, II and III, Algorithm 3), and open the studio on it — or, with no display, write the outputs and say where they are.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/setup.sh
bash scripts/build.sh
scene="${1:-data/scenes/office.json}"
out="${2:-out/$(basename "$scene" .json)}"
./build/cli/porter info "$scene"
./build/cli/porter plan "$scene" --out "$out" || echo "porter plan failed: see $out/report.json (reason, attempts)"
if [ -n "${DISPLAY:-}" ] && [ -x build/gui/porter-studio ]; then
  # The studio runs the same stages again (same seed, same animation) so that each can be inspected and rerun.
  exec ./build/gui/porter-studio "$scene" --run
fi
if [ -x build/gui/porter-studio ] && command -v xvfb-run >/dev/null 2>&1; then
  xvfb-run -a -s "-screen 0 1400x900x24" ./build/gui/porter-studio "$scene" --run --window \
    --screenshot "$out/studio.png" --size 1280x968 --quit 2>/dev/null || true
fi
echo "no display; outputs:"
ls -1 "$out"/* | sed "s/^/  /"
