#!/usr/bin/env bash
# Regenerates docs/report-screenshot.png, the README's picture of the HTML report of the
# default clip: runs the main job (tools/run.sh, which writes build/out/cmu_01_01_jump.report.html)
# unless that page exists already (POISE_RERUN=1 redoes it), then photographs the page in
# headless Chromium at a frame in the middle of the jump.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
page="$root/build/out/cmu_01_01_jump.report.html"
if [ ! -f "$page" ] || [ "${POISE_RERUN:-0}" = 1 ]; then
  # run.sh exits 1 when the time limit stops the solve; the page still shows its best point.
  bash "$root/tools/run.sh" || [ -f "$page" ]
fi
node "$root/tools/report-viewer/browser_test.js" "$page" "$root/build/artifacts/report" \
  --screenshot-only "$root/docs/report-screenshot.png"
