#!/usr/bin/env bash
# The sanitizer part of CI (called by scripts/test.sh; docs/reliability.md, "Sanitizers"):
# builds hic-sim, its tests and the libFuzzer harnesses once, with clang under AddressSanitizer
# and UndefinedBehaviorSanitizer (scripts/sanitized-build.sh, ./build-fuzz), runs the unit and
# CLI tests and the fuzz corpus replay there, leak checking on and every report fatal
# (-fno-sanitize-recover), then each fuzz harness for a bounded time (scripts/fuzz.sh, same
# build). The golden-trace tests are left to the normal build (they check numbers, not memory,
# and take most of the time under ASan).
#
# Usage: scripts/sanitize.sh [FUZZ_SECONDS]   (default 30 per harness; 0 skips fuzzing)
set -euo pipefail
cd "$(dirname "$0")/.."
fuzz_seconds=${1:-30}
start=$(date +%s)

bash scripts/sanitized-build.sh
built=$(date +%s)

# Any report fails the test that raised it; leaks are checked at exit of every process.
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:halt_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir "${FUZZ_BUILD_DIR:-build-fuzz}" --output-on-failure -j "$(nproc)" \
  -L 'unit|cli|fuzz' -LE 'golden|bench'
tested=$(date +%s)

# scripts/fuzz.sh sets its own sanitizer options; the harnesses are built already.
if [ "$fuzz_seconds" != 0 ]; then
  env -u ASAN_OPTIONS -u UBSAN_OPTIONS bash scripts/fuzz.sh "$fuzz_seconds"
fi
done_at=$(date +%s)
echo "sanitize: build $((built - start)) s, tests $((tested - built)) s," \
  "fuzzing $((done_at - tested)) s, total $((done_at - start)) s"
