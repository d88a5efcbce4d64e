#!/usr/bin/env bash
# The README's main command: install, build, plan the bundled default mission into out/default.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh
./build/bin/ompl_glider plan --out out/default
