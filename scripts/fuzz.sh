#!/usr/bin/env bash
# Builds the libFuzzer harnesses (tests/fuzz/fuzz_*.cpp) with clang under ASan + UBSan (the
# sanitizer build of scripts/sanitized-build.sh, which scripts/sanitize.sh's tests share) and runs
# each for a bounded time: scripts/fuzz.sh [SECONDS_PER_HARNESS] [HARNESS...]
#   SECONDS_PER_HARNESS  default 30; HARNESS defaults to every fuzz_* built.
#   FUZZ_BUILD_DIR       build directory (default build-fuzz), with ccache when it is installed.
#   FUZZ_JOBS            parallel build jobs (default 2).
#   FUZZ_PARALLEL        harnesses fuzzed at the same time (default: the number of cores).
#   FUZZ_TIMEOUT         seconds one input may take (default 25: wall-clock, and a degree-64
#                        impedance costs about 1 s of CPU under ASan, more on a loaded machine).
# Each harness starts from its regression corpus (tests/fuzz/corpus/NAME, never written here)
# plus a working corpus in $FUZZ_BUILD_DIR/corpus/NAME that grows across runs. A crash, a
# sanitizer report, a leak, a timeout (FUZZ_TIMEOUT per input) or more than 2 GB of memory
# stops that harness; the input is saved under $FUZZ_BUILD_DIR/artifacts/NAME/ and the script exits 1
# after running the others. Prints one line per harness, in order: executions, seconds, result.
# See docs/reliability.md, "Fuzzing".
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-30}"
shift || true
build="${FUZZ_BUILD_DIR:-build-fuzz}"
jobs="${FUZZ_JOBS:-2}"
parallel="${FUZZ_PARALLEL:-$(nproc)}"
timeout="${FUZZ_TIMEOUT:-25}"

harnesses=("$@")
if [[ ${#harnesses[@]} -eq 0 ]]; then
  for source in tests/fuzz/fuzz_*.cpp; do
    name="$(basename "$source" .cpp)"
    harnesses+=("${name#fuzz_}")
  done
fi
targets=()
for name in "${harnesses[@]}"; do targets+=("fuzz_$name"); done
FUZZ_BUILD_DIR="$build" FUZZ_JOBS="$jobs" bash scripts/sanitized-build.sh "${targets[@]}"

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:${ASAN_OPTIONS:-}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:${UBSAN_OPTIONS:-}"
# One harness: its log and exit status in $build/fuzz_NAME.{log,rc}.
fuzz_one() {
  local name="$1"
  local work="$build/corpus/$name" artifacts="$build/artifacts/$name"
  local log="$build/fuzz_$name.log" dict=()
  mkdir -p "$work" "$artifacts"
  if [[ -f "tests/fuzz/$name.dict" ]]; then dict=(-dict="tests/fuzz/$name.dict"); fi
  set +e
  "$build/tests/fuzz/fuzz_$name" "$work" "tests/fuzz/corpus/$name" "${dict[@]}" \
    -max_total_time="$seconds" -timeout="$timeout" -rss_limit_mb=2048 -max_len=65536 \
    -print_final_stats=1 -artifact_prefix="$artifacts/" >"$log" 2>&1
  echo $? >"$build/fuzz_$name.rc"
}

# FUZZ_PARALLEL harnesses at a time (default: one per core); each is single-threaded.
running=0
for name in "${harnesses[@]}"; do
  if [[ $running -ge $parallel ]]; then wait -n || true; running=$((running - 1)); fi
  fuzz_one "$name" &
  running=$((running + 1))
done
wait

status=0
for name in "${harnesses[@]}"; do
  log="$build/fuzz_$name.log"
  rc="$(cat "$build/fuzz_$name.rc")"
  runs="$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || true)"
  if [[ $rc -eq 0 ]]; then
    echo "fuzz_$name: ${runs:-?} executions in ${seconds} s, no finding"
  else
    echo "fuzz_$name: FINDING (exit $rc) after ${runs:-?} executions; see $log and $build/artifacts/$name/"
    status=1
  fi
done
exit "$status"
