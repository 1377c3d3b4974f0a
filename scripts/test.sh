#!/usr/bin/env bash
# The README's second command (and CI's, through .ci/run): install what is missing, build, run
# the whole test suite (unit tests, CLI tests, golden traces) through CTest, then the sanitizer
# part (scripts/sanitize.sh; docs/reliability.md, "Sanitizers"): the unit and CLI tests and the
# fuzz corpus replay again under AddressSanitizer + UBSan (GCC, leak checking on), and each
# libFuzzer harness for HIC_SIM_FUZZ_SECONDS (default 60). HIC_SIM_SANITIZE=0 skips that part
# (about 30 of the 40 minutes on 2 cores, measured in docs/reliability.md).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)"
if [ "${HIC_SIM_SANITIZE:-1}" != 0 ]; then
  bash scripts/sanitize.sh "${HIC_SIM_FUZZ_SECONDS:-60}"
fi
