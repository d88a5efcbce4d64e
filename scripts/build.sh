#!/usr/bin/env bash
# Installs the dependencies (idempotent) and configures and builds into build/. Safe to re-run.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
