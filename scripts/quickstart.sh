#!/usr/bin/env bash
# The README's first command: install what is missing, build, run the built-in default
# scenario (the peg-in-the-hole task) and write its trace to out/default.csv.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
mkdir -p out
./build/src/cli/hic-sim run -o out/default.csv
echo "quickstart: trace written to out/default.csv"
