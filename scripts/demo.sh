#!/usr/bin/env bash
# Sets up (when something is missing), builds and runs the embedded demo.
# Usage: scripts/demo.sh [extra corridor_push demo options]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
BUILD_DIR=${BUILD_DIR:-build}
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release
cmake --build "$BUILD_DIR" -j "$(nproc)" --target corridor_push
exec "$BUILD_DIR/apps/corridor_push" demo --out out/demo "$@"
