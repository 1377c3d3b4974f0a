#!/usr/bin/env bash
# Configures and builds hic-sim in ./build (Release, all targets).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DHIC_SIM_WERROR=ON >/dev/null
cmake --build build -j "$(nproc)"
