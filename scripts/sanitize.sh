#!/usr/bin/env bash
# The unit tests built with AddressSanitizer + UndefinedBehaviorSanitizer
# (gcc) in build-asan/, and run: any sanitizer report fails the test that
# triggered it. To fit the CI budget (the whole of .ci/run under 30 min on 2
# cores) this builds the module test programs, not the executable's
# process tests (apps, calib CLI, robot CLI: those spawn corridor_push and
# take minutes), and leaves out the slow closed-loop suites listed in
# SANITIZE_EXCLUDE; the plain build in scripts/test.sh runs all of them.
# Usage: scripts/sanitize.sh [extra ctest args]
# Env:   SANITIZE_TARGETS, SANITIZE_EXCLUDE (a ctest -E regex), BUILD_DIR, JOBS.
set -euo pipefail
cd "$(dirname "$0")/.."

if ! bash scripts/setup.sh; then
  echo "sanitize.sh: setup failed" >&2
  exit 1
fi

BUILD_DIR=${BUILD_DIR:-build-asan}
JOBS=${JOBS:-$(nproc)}
TARGETS=${SANITIZE_TARGETS:-core_tests control_tests planning_tests perception_tests test_robot_io sim_tests}
EXCLUDE=${SANITIZE_EXCLUDE:-ClosedLoop|EndToEnd}
SAN="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"

# -O1: a sanitizer build is about finding faults, and -O1 keeps both the
# build and the instrumented tests fast enough; assertions stay on.
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" \
  -DCMAKE_CXX_FLAGS="$SAN" -DCMAKE_EXE_LINKER_FLAGS="$SAN" -DCMAKE_SHARED_LINKER_FLAGS="$SAN" \
  -DCP_BUILD_BENCH=OFF -DCP_WERROR=OFF >/dev/null
# shellcheck disable=SC2086
cmake --build "$BUILD_DIR" -j "$JOBS" --target $TARGETS

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# Programs not built here appear to ctest as "<name>_NOT_BUILT" tests: skipped.
cd "$BUILD_DIR"
ctest --output-on-failure -j "$JOBS" -E "_NOT_BUILT|$EXCLUDE" "$@"
