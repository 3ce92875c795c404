#!/usr/bin/env bash
# Builds the libFuzzer harnesses of fuzz/ with clang (AddressSanitizer +
# UndefinedBehaviorSanitizer) in build-fuzz/ and runs each for a bounded
# time from its seed corpus in fuzz/corpus/<harness>/. Fails on any finding
# (crash, sanitizer report, leak, slow input, out of memory); the input that
# triggered it is kept in build-fuzz/artifacts/<harness>/.
# Usage: scripts/fuzz.sh [harness...]     (default: every harness)
# Env:   FUZZ_SECONDS (per harness, default 60), FUZZ_BUILD_DIR, JOBS.
set -euo pipefail
cd "$(dirname "$0")/.."

if ! bash scripts/setup.sh; then
  echo "fuzz.sh: setup failed" >&2
  exit 1
fi

BUILD_DIR=${FUZZ_BUILD_DIR:-build-fuzz}
SECONDS_EACH=${FUZZ_SECONDS:-60}
JOBS=${JOBS:-$(nproc)}

cmake -S fuzz -B "$BUILD_DIR" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$BUILD_DIR" -j "$JOBS" --target fuzzers

if [ $# -gt 0 ]; then
  harnesses=("$@")
else
  harnesses=()
  for d in fuzz/corpus/*/; do harnesses+=("$(basename "$d")"); done
fi

# Every finding aborts with a stack trace; leaks count as findings.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:symbolize=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

failed=()
summary=()
for h in "${harnesses[@]}"; do
  bin="$BUILD_DIR/fuzz_$h"
  seeds="fuzz/corpus/$h"
  [ -x "$bin" ] || { echo "fuzz.sh: no harness $bin" >&2; exit 2; }
  # New inputs go to a working corpus in the build dir: the committed seeds stay small.
  work="$BUILD_DIR/corpus/$h"
  artifacts="$BUILD_DIR/artifacts/$h/"
  mkdir -p "$work" "$artifacts"
  log="$BUILD_DIR/fuzz_$h.log"
  echo "== fuzz_$h: ${SECONDS_EACH}s"
  rc=0
  "$bin" -max_total_time="$SECONDS_EACH" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$artifacts" "$work" "$seeds" >"$log" 2>&1 || rc=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
  if [ "$rc" -ne 0 ]; then
    failed+=("$h")
    echo "fuzz_$h: FINDING (exit $rc); last lines of $log:" >&2
    tail -40 "$log" >&2
  fi
  summary+=("$(printf '%-16s %10s runs %8s exec/s  cov %6s  %s' "$h" "${runs:-?}" "${rate:-?}" "${cov:-?}" \
    "$([ "$rc" -eq 0 ] && echo ok || echo FINDING)")")
done

echo "== fuzz summary (${SECONDS_EACH}s each)"
printf '%s\n' "${summary[@]}"
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz.sh: findings in: ${failed[*]} (inputs in $BUILD_DIR/artifacts/)" >&2
  exit 1
fi
