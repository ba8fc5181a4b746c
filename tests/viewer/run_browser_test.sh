#!/usr/bin/env bash
# ctest's Viewer.TheLabReplaysInHeadlessChromium: the lab explored (no step PNGs, the viewer
# only), then its viewer opened in headless Chromium (viewer_browser_test.cjs). Screenshots and
# the mission stay in OUT for a person to look at.
#   run_browser_test.sh GRIDNBV NODE_MODULES OUT CHROMIUM
set -euo pipefail
gridnbv=$1 node_modules=$2 out=$3 chromium=$4
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$out"
"$gridnbv" explore --world builtin:lab --out "$out/lab" --force --quiet --no-images
NODE_PATH="$node_modules" node "$here/viewer_browser_test.cjs" "$out/lab/viewer" "$out/screenshots" \
  --chromium "$chromium"
echo "screenshots: $out/screenshots"
