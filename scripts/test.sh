#!/usr/bin/env bash
# Sets up (when something is missing), configures, builds and runs every test.
# Usage: scripts/test.sh [extra ctest args]
set -euo pipefail
cd "$(dirname "$0")/.."

if ! bash scripts/setup.sh; then
  echo "test.sh: setup failed" >&2
  exit 1
fi

BUILD_DIR=${BUILD_DIR:-build}
JOBS=${JOBS:-$(nproc)}
WERROR=OFF
if [ "${CI:-}" = "true" ]; then WERROR=ON; fi

echo "test.sh: setup done at $SECONDS s"
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release -DCP_WERROR="$WERROR"
cmake --build "$BUILD_DIR" -j "$JOBS"
echo "test.sh: build done at $SECONDS s"
cd "$BUILD_DIR"
ctest --output-on-failure -j "$JOBS" "$@"
echo "test.sh: tests done at $SECONDS s"
