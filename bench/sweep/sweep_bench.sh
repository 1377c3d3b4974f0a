#!/usr/bin/env bash
# Sweep throughput (docs/sweep.md): Fig. 5 variants per second at -j 1 and -j 2, no traces.
# Usage: bench/sweep/sweep_bench.sh [HIC_SIM] [SWEEP]   (default: build/src/cli/hic-sim and the
# 1,000-variant grid; give bench/sweep/fig5_10k.json for the 10,000-variant target).
# Uses farm-bench when it is on PATH (median of 3 whole-process runs), else one timed run each.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
HIC_SIM=${1:-$here/../../build/src/cli/hic-sim}
SWEEP=${2:-$here/fig5_1k.json}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for j in 1 2; do
  echo "== -j $j: $SWEEP"
  if command -v farm-bench >/dev/null; then
    farm-bench -n 3 --warmup 0 --timeout 1200 -- sh -c "rm -rf '$out/j$j'; exec '$HIC_SIM' sweep '$SWEEP' -o '$out/j$j' -j $j --progress summary"
  else
    /usr/bin/time -f "wall %e s, cpu %U s user" "$HIC_SIM" sweep "$SWEEP" -o "$out/j$j" -j "$j" --progress summary
  fi
done
