#!/usr/bin/env bash
# The README's second command (and CI's, through .ci/run): install what is missing, build, run
# the whole test suite (unit tests, CLI tests, golden traces, Python) through CTest, then the
# sanitizer part (scripts/sanitize.sh; docs/reliability.md, "Sanitizers"): one clang build
# under AddressSanitizer + UBSan (leak checking on) runs the unit and CLI tests and the fuzz
# corpus replay again, and its libFuzzer harnesses each for HIC_SIM_FUZZ_SECONDS (default 30;
# 0 skips them). HIC_SIM_SANITIZE=0 skips the whole sanitizer part.
#
#   bash scripts/test.sh --quick   the unit and CLI tests of the normal build only (no golden
#                                  traces, Python, packaging, sanitizers or fuzzing)
# The times of each part are measured in docs/reliability.md, "Sanitizers".
set -euo pipefail
cd "$(dirname "$0")/.."
quick=0
case "${1:-}" in
  --quick) quick=1 ;;
  "") ;;
  *) echo "usage: scripts/test.sh [--quick]" >&2; exit 2 ;;
esac
bash scripts/install-deps.sh
bash scripts/build.sh
if [ "$quick" = 1 ]; then
  ctest --test-dir build --output-on-failure -j "$(nproc)" -L 'unit|cli'
  exit 0
fi
ctest --test-dir build --output-on-failure -j "$(nproc)"
if [ "${HIC_SIM_SANITIZE:-1}" != 0 ]; then
  bash scripts/sanitize.sh "${HIC_SIM_FUZZ_SECONDS:-30}"
fi
