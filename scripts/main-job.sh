#!/usr/bin/env bash
# The README's main command: install, build, plan the bundled default mission (Newcastle to Sydney on the bundled
# EAC-like forecast) into out/default: result.json, summary.txt, the PNG plots, and the pilot's exports
# (GeoJSON, KML, CSV, Slocum goto/yo .ma files) in out/default/exports. Idempotent.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh
./build/bin/ompl_glider plan --out out/default
./build/bin/ompl_glider export out/default/result.json --format all --out out/default/exports
echo "main job done: see out/default (result.json, *.png) and out/default/exports"
