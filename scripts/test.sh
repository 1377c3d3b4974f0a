#!/usr/bin/env bash
# The README's second command (and CI's, through .ci/run): install what is missing, build, run
# the whole test suite (unit tests, CLI tests, golden traces) through CTest, then the sanitizer
# part (scripts/sanitize.sh; docs/reliability.md, "Sanitizers"): the unit and CLI tests and the
# fuzz corpus replay again under AddressSanitizer + UBSan (GCC, leak checking on).
# HIC_SIM_FUZZ_SECONDS=60 also builds the libFuzzer harnesses and runs each that long: not the
# default while an open finding (a slow impedance, docs/reliability.md "Fuzzing") can make a
# 60 s run fail at random. HIC_SIM_SANITIZE=0 skips the sanitizer part (about 15 of the 26
# minutes on 2 cores, measured in docs/reliability.md).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)"
if [ "${HIC_SIM_SANITIZE:-1}" != 0 ]; then
  bash scripts/sanitize.sh "${HIC_SIM_FUZZ_SECONDS:-0}"
fi
