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

# Issue 11 item 9. No --columns: positions and forces in two panels, with their units.
expect_exit 0 peg.csv -o default.svg --script default.gp
expect_in default.gp "set multiplot layout 2,1"
expect_in default.gp "position x1, xm1, x2, xm2 (m)"
expect_in default.gp "force F1, Fm1, F2, Fm2 (N)"
# Panels aligned on time (fixed margins); a margin above autoscale for constant commands.
expect_in default.gp "set lmargin at screen 0.1"
expect_in default.gp "set offsets 0, 0, graph 0.05, graph 0.05"
# Mixed units are split, never on one axis.
expect_exit 0 long.csv --columns v1,F1,vm1 -o mixed.svg --script mixed.gp
expect_in mixed.gp "velocity v1, vm1 (m/s)"
expect_in mixed.gp "force F1 (N)"
# PDF through pdfcairo.
expect_exit 0 long.csv --columns v1 -o v1.pdf
[ "$(head -c 5 v1.pdf)" = "%PDF-" ] || fail "v1.pdf is not a PDF"
# Overlay of several traces, the legend naming each file; ranges and log axes; --json.
expect_exit 0 long.csv short.csv --columns v1 -o overlay.svg --script overlay.gp --xrange 0.01:0.05 \
  --yrange :0.2 --logx --json
expect_in overlay.gp 'title "v1 (long.csv)"'
expect_in overlay.gp 'title "v1 (short.csv)"'
expect_in overlay.gp "set xrange [0.01:0.05]"
expect_in overlay.gp "set yrange [*:0.2]"
expect_in overlay.gp "set logscale x"
"$PY" -c "import json,sys; r=json.load(open(sys.argv[1])); assert r['output']=='overlay.svg' and r['format']=='svg' and r['panels'][0]['series']==['v1 (long.csv)','v1 (short.csv)'], r" "$WORK/out" ||
  fail "plot --json: $(cat "$WORK/out")"
expect_exit 2 long.csv --columns v1 --xrange 2:1 -o x.svg
expect_in "$WORK/err" "--xrange '2:1'"
# '-' as the trace and as the output.
"$HIC_SIM" plot - --columns v1 -o - --format png <long.csv >stdout.png 2>"$WORK/err" || fail "plot - -o -"
[ "$(head -c 4 stdout.png | tail -c 3)" = "PNG" ] || fail "stdout.png is not a PNG"
expect_exit 0 -q long.csv --columns v1 -o quiet.svg
[ -s "$WORK/out" ] && fail "plot -q printed: $(cat "$WORK/out")"
# Fig. 11: equal scales in x1 and x2, the tool tip drawn beside the wrist, a zoom on the hole.
expect_exit 0 peg.csv --figure 11 -o fig11.svg --script fig11.gp
[ "$(grep -c 'set size ratio -1' fig11.gp)" -eq 2 ] || fail "fig11: equal aspect in both panels"
expect_in fig11.gp 'title "tool tip (p1, p2)"'
# Bode: a compact legend inside the magnitude panel, none repeated in the phase panel.
expect_exit 0 --bode fig6.csv -o bode.svg --script bode.gp
expect_in bode.gp "set key inside left bottom opaque box"
expect_in bode.gp "unset key"
# gnuplot's messages name the user's output, not the temporary file.
printf '#!/bin/sh\ncat >/dev/null; echo "cannot open $PWD/bad.svg.tmp.x" >&2; exit 1\n' >fake_gnuplot
chmod +x fake_gnuplot
HIC_GNUPLOT=$WORK/fake_gnuplot expect_exit 3 long.csv --columns v1 -o bad.svg
expect_in "$WORK/err" "drawing 'bad.svg'"

# Errors: unknown column (2), bad extension (2), missing gnuplot (3).
expect_exit 2 long.csv --columns v7 -o x.svg
expect_in "$WORK/err" "no column 'v7'"
expect_in "$WORK/err" "long.csv"
expect_exit 2 long.csv --columns v1 -o x.jpg
HIC_GNUPLOT=/nonexistent/gnuplot expect_exit 3 long.csv --columns v1 -o x.svg
expect_in "$WORK/err" "gnuplot-nox"
[ ! -e x.svg ] || fail "x.svg left behind by a failed plot"

finish
