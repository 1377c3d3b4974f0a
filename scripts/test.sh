#!/usr/bin/env bash
# The README's second command (and CI's, through .ci/run): install what is missing, build, run
# the whole test suite (unit tests, CLI tests, golden traces) through CTest, then the sanitizer
# part (scripts/sanitize.sh; docs/reliability.md, "Sanitizers"): the unit and CLI tests and the
# fuzz corpus replay again under AddressSanitizer + UBSan (GCC, leak checking on), then builds
# the libFuzzer harnesses (clang) and runs each for HIC_SIM_FUZZ_SECONDS (default 60; 0 skips
# it). HIC_SIM_SANITIZE=0 skips the whole sanitizer part (the times of each part are measured
# in docs/reliability.md, "Sanitizers").
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)"
if [ "${HIC_SIM_SANITIZE:-1}" != 0 ]; then
  bash scripts/sanitize.sh "${HIC_SIM_FUZZ_SECONDS:-60}"
fi
