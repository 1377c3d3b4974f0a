#!/usr/bin/env bash
# Builds the libFuzzer harnesses (tests/fuzz/fuzz_*.cpp) with clang under ASan + UBSan and runs
# each for a bounded time: scripts/fuzz.sh [SECONDS_PER_HARNESS] [HARNESS...]
#   SECONDS_PER_HARNESS  default 60; HARNESS defaults to every fuzz_* built.
#   FUZZ_BUILD_DIR       build directory (default build-fuzz), configured once, with ccache when
#                        it is installed.
#   FUZZ_JOBS            parallel build jobs (default 2).
# Each harness starts from its regression corpus (tests/fuzz/corpus/NAME, never written here)
# plus a working corpus in $FUZZ_BUILD_DIR/corpus/NAME that grows across runs. A crash, a
# sanitizer report, a leak, a timeout (10 s per input) or more than 2 GB of memory stops that
# harness; the input is saved under $FUZZ_BUILD_DIR/artifacts/NAME/ and the script exits 1
# after running the others. Prints one line per harness: executions, seconds, result.
# See docs/reliability.md, "Fuzzing".
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
shift || true
build="${FUZZ_BUILD_DIR:-build-fuzz}"
jobs="${FUZZ_JOBS:-2}"

launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  CC=clang CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DHIC_SIM_FUZZ=ON -DHIC_SIM_BUILD_TESTS=OFF -DHIC_SIM_BUILD_BENCHMARKS=OFF \
    "${launcher[@]}" >/dev/null
fi
harnesses=("$@")
if [[ ${#harnesses[@]} -eq 0 ]]; then
  for source in tests/fuzz/fuzz_*.cpp; do
    name="$(basename "$source" .cpp)"
    harnesses+=("${name#fuzz_}")
  done
fi
targets=()
for name in "${harnesses[@]}"; do targets+=("fuzz_$name"); done
cmake --build "$build" -j"$jobs" --target "${targets[@]}"

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:${ASAN_OPTIONS:-}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:${UBSAN_OPTIONS:-}"
status=0
for name in "${harnesses[@]}"; do
  work="$build/corpus/$name"
  artifacts="$build/artifacts/$name"
  mkdir -p "$work" "$artifacts"
  log="$build/fuzz_$name.log"
  dict=()
  if [[ -f "tests/fuzz/$name.dict" ]]; then dict=(-dict="tests/fuzz/$name.dict"); fi
  set +e
  "$build/tests/fuzz/fuzz_$name" "$work" "tests/fuzz/corpus/$name" "${dict[@]}" \
    -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
    -print_final_stats=1 -artifact_prefix="$artifacts/" >"$log" 2>&1
  rc=$?
  set -e
  runs="$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || true)"
  if [[ $rc -eq 0 ]]; then
    echo "fuzz_$name: ${runs:-?} executions in ${seconds} s, no finding"
  else
    echo "fuzz_$name: FINDING (exit $rc) after ${runs:-?} executions; see $log and $artifacts/"
    status=1
  fi
done
exit "$status"
