#!/usr/bin/env bash
# The README's second command: install what is missing, build, run the whole test suite
# (unit tests, CLI tests, golden traces) through CTest. HIC_SIM_SANITIZE=1 adds the same unit
# and CLI tests under AddressSanitizer + UBSan and the fuzz harnesses for 60 s each
# (scripts/sanitize.sh; docs/reliability.md, "Sanitizers"): not yet the default, because its
# time on CI's 2 cores has not been measured to fit the 90 minutes.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)"
if [ "${HIC_SIM_SANITIZE:-0}" != 0 ]; then
  bash scripts/sanitize.sh 60
fi
