#!/usr/bin/env bash
# Regenerates docs/figures/ from hic-sim's own runs (docs/plots.md):
#   fig11.png  path of the wrist in the plane, with the surface and the hole (Fig. 11)
#   fig12.png  x1 and its command against time (Fig. 12)
#   fig13.png  x1 force and position against time (Fig. 13)
#   fig6-bode.png  Bode plot of the Fig. 6 notch design (eqs. 11, 13, 19)
# Usage: scripts/make-figures.sh [HIC_SIM]   (default: build/src/cli/hic-sim)
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
HIC_SIM=${1:-${HIC_SIM:-$ROOT/build/src/cli/hic-sim}}
OUT=$ROOT/docs/figures
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
mkdir -p "$OUT"

PEG=$ROOT/scenarios/peg_in_hole.json
"$HIC_SIM" run "$PEG" -o "$WORK/peg.csv" >/dev/null
"$HIC_SIM" plot "$WORK/peg.csv" --figure 11 --scenario "$PEG" -o "$OUT/fig11.png" --width 800 --height 620
"$HIC_SIM" plot "$WORK/peg.csv" --figure 12 -o "$OUT/fig12.png" --width 800 --height 400
"$HIC_SIM" plot "$WORK/peg.csv" --figure 13 -o "$OUT/fig13.png" --width 800 --height 650

FIG6=$ROOT/scenarios/fig6_capacitive_notch.json
"$HIC_SIM" analyze "$FIG6" --csv "$WORK/fig6.csv" --from 1 --to 3000 --points 600 >/dev/null
"$HIC_SIM" plot --bode "$WORK/fig6.csv" \
  --columns grind.1.v/v_e,grind.1.F/v_e,grind.1.F/F_m.sampled \
  --title "Fig. 6 design: Zm = M s + B (s + w)^2/(s^2 + w^2), Ze = Be + Ke/s" \
  -o "$OUT/fig6-bode.png" --width 900 --height 650
ls -l "$OUT"
