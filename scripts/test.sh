#!/usr/bin/env bash
# The README's test command: install, build, run every test under ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh
cd build
ctest --output-on-failure -j"$(nproc)"
