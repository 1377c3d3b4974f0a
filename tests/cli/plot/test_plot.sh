#!/usr/bin/env bash
# CLI test of `hic-sim plot`. Usage: test_plot.sh HIC_SIM SOURCE_DIR
source "$(dirname "$0")/../cli_test_lib.sh" plot "$1" "${2:-}"
CHECK=$SRC/tests/cli/plot/check_image.py
cd "$WORK"
# Two runs of Fig. 5 with 60 and 600 rows (output.every via the sample rate, not the data).
"$HIC_SIM" run "$SRC/scenarios/fig5_resistive_position.json" -o long.csv >/dev/null || fail "run"
head -n 61 long.csv >short.csv

expect_exit 0 long.csv --columns v1,vm1 -o long.svg
expect_exit 0 short.csv --columns v1,vm1 -o short.svg
n_long=$($PY "$CHECK" svg long.svg) || fail "long.svg is not valid SVG"
n_short=$($PY "$CHECK" svg short.svg) || fail "short.svg is not valid SVG"
# The data path has one point per row: the longest path grows with the data.
[ "${n_long:-0}" -ge 3000 ] || fail "long.svg: longest path has ${n_long:-?} points, want >= 3000"
[ "${n_short:-0}" -ge 60 ] && [ "${n_short:-0}" -lt 600 ] || fail "short.svg: ${n_short:-?} points"

expect_exit 0 long.csv --columns v1,vm1 -o long.png --title "velocity"
size=$(stat -c %s long.png)
[ "$size" -gt 8000 ] || fail "long.png is only $size bytes"
$PY "$CHECK" png long.png 8 0.01 >/dev/null || fail "long.png looks blank"

# The peg figures on a short peg-in-the-hole run (Fig. 11 with the surface from the scenario).
"$HIC_SIM" run "$SRC/scenarios/peg_in_hole.json" -o peg.csv >/dev/null || fail "peg run"
for f in 11 12 13; do
  expect_exit 0 peg.csv --figure $f --scenario "$SRC/scenarios/peg_in_hole.json" -o fig$f.png
  [ "$(stat -c %s fig$f.png)" -gt 8000 ] || fail "fig$f.png is too small"
done
$PY "$CHECK" png fig11.png 6 0.005 >/dev/null || fail "fig11.png looks blank"
expect_exit 0 peg.csv --figure 13 -o fig13.svg --script fig13.gp
expect_in fig13.gp "set label \"press\""
expect_in fig13.gp "force F1, Fm1 (N)"

# Bode plot of the Fig. 6 analysis.
"$HIC_SIM" analyze "$SRC/scenarios/fig6_capacitive_notch.json" --csv fig6.csv --from 1 --to 1000 \
  --points 200 >/dev/null || fail "analyze"
expect_exit 0 --bode fig6.csv --columns grind.1.v/v_e -o bode.png
$PY "$CHECK" png bode.png 8 0.01 >/dev/null || fail "bode.png looks blank"

# Errors: unknown column (2), bad extension (2), missing gnuplot (3).
expect_exit 2 long.csv --columns v7 -o x.svg
expect_in "$WORK/err" "no column 'v7'"
expect_exit 2 long.csv --columns v1 -o x.pdf
HIC_GNUPLOT=/nonexistent/gnuplot expect_exit 3 long.csv --columns v1 -o x.svg
expect_in "$WORK/err" "gnuplot-nox"
[ ! -e x.svg ] || fail "x.svg left behind by a failed plot"

finish
