#!/usr/bin/env bash
# Design chart speed (docs/design.md, "Speed"): the 200 x 200 chart of bench/design/
# chart_200x200.json over its 3-environment range, whole process (load, grid, chart as SVG,
# report), without the verification runs, at -j 1 and -j 2. Target: < 2 s at -j 2 on 2 cores.
# Usage: bench/design/design_bench.sh [HIC_SIM]   (default: build/src/cli/hic-sim)
# Uses farm-bench when it is on PATH (median of 3 whole-process runs), else one timed run each.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
HIC_SIM=${1:-$here/../../build/src/cli/hic-sim}
DESIGN=$here/chart_200x200.json
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for j in 1 2; do
  echo "== -j $j: $DESIGN"
  cmd="'$HIC_SIM' design '$DESIGN' -o '$out/j$j' -j $j --no-verify --format svg -q"
  if command -v farm-bench >/dev/null; then
    farm-bench -n 3 --warmup 0 --timeout 600 -- sh -c "$cmd"
  else
    /usr/bin/time -f "wall %e s, cpu %U s user" sh -c "$cmd"
  fi
done
