#!/usr/bin/env bash
# The sanitizer part of CI (called by scripts/test.sh; docs/reliability.md, "Sanitizers"):
# builds hic-sim and its tests with GCC's AddressSanitizer and UndefinedBehaviorSanitizer in
# ./build-asan, leak checking on and every report fatal (-fno-sanitize-recover), runs the unit
# and CLI tests (and the fuzz corpus replay) under them, then the fuzz harnesses for a bounded
# time when scripts/fuzz.sh exists. The golden-trace tests are left to the normal build (they check numbers, not memory,
# and take most of the time under ASan).
#
# Usage: scripts/sanitize.sh [FUZZ_SECONDS]   (default 60 per harness; 0 skips fuzzing)
set -euo pipefail
cd "$(dirname "$0")/.."
fuzz_seconds=${1:-60}
start=$(date +%s)

launcher=()
if command -v ccache >/dev/null 2>&1; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
san="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
# -O1 keeps the stacks readable and the tests fast enough; benchmarks are not built.
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHIC_SIM_WERROR=ON \
  -DHIC_SIM_BUILD_BENCHMARKS=OFF "${launcher[@]}" \
  -DCMAKE_CXX_COMPILER=g++ -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
  -DCMAKE_CXX_FLAGS="$san" -DCMAKE_EXE_LINKER_FLAGS="$san" -DCMAKE_SHARED_LINKER_FLAGS="$san" \
  >/dev/null
cmake --build build-asan -j "$(nproc)"
built=$(date +%s)

# Any report fails the test that raised it; leaks are checked at exit of every process.
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:halt_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir build-asan --output-on-failure -j "$(nproc)" -L 'unit|cli|fuzz' -LE 'golden|bench'
tested=$(date +%s)

# scripts/fuzz.sh (clang, libFuzzer, its own build-fuzz/) sets its own sanitizer options.
if [ "$fuzz_seconds" != 0 ] && [ -f scripts/fuzz.sh ]; then
  env -u ASAN_OPTIONS -u UBSAN_OPTIONS bash scripts/fuzz.sh "$fuzz_seconds"
fi
done_at=$(date +%s)
echo "sanitize: build $((built - start)) s, tests $((tested - built)) s," \
  "fuzzing $((done_at - tested)) s, total $((done_at - start)) s"
