#!/usr/bin/env bash
# The main job: installs what is missing, builds, runs every shipped scenario and
# study, and writes the results under out/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
scripts/build.sh
mkdir -p out
status=0
# Every scenario and study, in parallel threads (one folder each under out/).
build/fdyn batch data/scenarios/*.yaml data/scenarios/nesc/*.yaml data/studies/*.yaml --out out || status=1
# Paper-style figures (PNG + SVG) for each result folder, then the index page.
for d in out/*/; do
  [ -f "$d/summary.json" ] || continue
  build/fdyn plot "$d" >/dev/null || status=1
done
build/fdyn index out || status=1
echo "main job: results in out/, open out/index.html" >&2
exit $status
