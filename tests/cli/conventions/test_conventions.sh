#!/usr/bin/env bash
# CLI conventions shared by every subcommand (issue 11 items 6, 7, 8, 10; docs/scenario-format.md,
# "Command-line use"). Usage: test_conventions.sh HIC_SIM SOURCE_DIR
source "$(dirname "$0")/../cli_test_lib.sh" run "$1" "${2:-}"
cd "$WORK"
FIG5=$SRC/scenarios/fig5_resistive_position.json
# hs CODE ARGS...: runs hic-sim ARGS (no subcommand implied); stdout/stderr in $WORK/out, err.
hs() {
  local want=$1
  shift
  "$HIC_SIM" "$@" >"$WORK/out" 2>"$WORK/err"
  local got=$?
  [ "$got" -eq "$want" ] || fail "hic-sim $* exited $got, expected $want; stderr: $(head -c 1500 "$WORK/err")"
}

# Item 6: a bare hic-sim prints the usage on stderr, exit 2, and writes no trace.
hs 2
expect_in "$WORK/err" "Subcommands:"
[ -s "$WORK/out" ] && fail "bare hic-sim printed on stdout"
[ -e peg_in_hole.csv ] && fail "bare hic-sim ran the peg task"
# `hic-sim run` with no file still runs the built-in task.
hs 0 run --no-trace
expect_in "$WORK/out" "<built-in peg_in_hole.json>"

# Item 8: --version on every subcommand.
for sub in validate check-duality run diff analyze plot; do
  hs 0 "$sub" --version
  expect_in "$WORK/out" "hic-sim "
done
# --every 0 says what it needs.
hs 2 run "$FIG5" --every 0
expect_in "$WORK/err" "must be >= 1"
# --param takes an expression over the file's parameters (Be = 5 in the file).
hs 0 run "$FIG5" --no-trace --json --param "Be=2*Be + B/30"
"$PY" -c "import json,sys; r=json.load(open(sys.argv[1])); assert r['ok'], r" "$WORK/out" || fail "run --json"
hs 0 run "$FIG5" --no-trace --param "Be=11" --json
cp "$WORK/out" numeric.json
hs 0 run "$FIG5" --no-trace --param "Be=2*Be + B/30" --json
"$PY" - numeric.json "$WORK/out" <<'PY' || fail "--param Be=2*Be+B/30 is not Be=11"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:])
assert a["axes"] == b["axes"], (a["axes"], b["axes"])
PY
hs 2 run "$FIG5" --param "Be=2*"
expect_in "$WORK/err" "--param 'Be=2*'"
hs 2 run "$FIG5" --param "Bee=2"
expect_in "$WORK/err" "did you mean 'Be'"
# -q prints no summary; -v says what it does on stderr; the two exclude each other.
hs 0 run "$FIG5" --no-trace -q
[ -s "$WORK/out" ] && fail "run -q printed: $(cat "$WORK/out")"
hs 0 run "$FIG5" --no-trace -v
expect_in "$WORK/err" "parameter Be = 5"
expect_in "$WORK/out" "outcome"
hs 2 run "$FIG5" -q -v

# Item 7: '-' is stdin for the scenario and stdout for the trace; the summary then goes to
# stderr, or to --summary FILE.
"$HIC_SIM" run - -o - --every 10 <"$FIG5" >stdin.csv 2>summary.txt || fail "run - -o -"
head -1 stdin.csv | grep -q '^t,stage,x1' || fail "trace on stdout: $(head -c 300 stdin.csv)"
expect_in summary.txt "scenario  fig5_resistive_position (<stdin>)"
"$HIC_SIM" run "$FIG5" -o - --json --summary summary.json >/dev/null 2>"$WORK/err" || fail "--summary"
[ -s "$WORK/err" ] && fail "stderr not empty with --summary: $(cat "$WORK/err")"
"$PY" -c "import json,sys; json.load(open(sys.argv[1]))" summary.json || fail "summary.json"
hs 2 run "$FIG5" -o - --summary -
# diff reads one trace from stdin; the README's example with --every 10 is the same.
"$HIC_SIM" diff "$SRC/tests/golden/fig5_resistive_position.csv" - --atol 1e-6 --rtol 1e-5 \
  --tol F1=2e-3 <stdin.csv >"$WORK/out" 2>&1 ||
  fail "diff golden - (exit $?): $(tail -3 "$WORK/out")"
hs 2 diff - - <stdin.csv
expect_in "$WORK/err" "one input only"
# analyze and check-duality take '-' too.
"$HIC_SIM" check-duality - <"$FIG5" >"$WORK/out" 2>"$WORK/err" || fail "check-duality -: $(cat "$WORK/err")"
expect_in "$WORK/out" "move   1     position"

# Item 8: check-duality --env/--manipulator runs the sampled-data check when given a rate, and
# rejects --param names neither impedance uses.
hs 0 check-duality --env "Be + Ke/s" --manipulator "M*s + B" --mode force --param Be=20 \
  --param Ke=2000 --param M=1 --param B=50 --sample-rate 1000 --robot-mass 2 --json
"$PY" -c "import json,sys; r=json.load(open(sys.argv[1])); s=r['checks'][0]['sampled_data']; assert s and s['stable'] and s['sample_rate']==1000, s" "$WORK/out" ||
  fail "check-duality --sample-rate: $(cat "$WORK/out")"
# The same design at 20 Hz is unstable when sampled: exit 1, the reason names the rate.
hs 1 check-duality --env "Be + Ke/s" --manipulator "M*s + B" --mode force --param Be=20 \
  --param Ke=2000 --param M=1 --param B=50 --sample-rate 20
expect_in "$WORK/out" "FAIL"
hs 2 check-duality --env "Be + Ke/s" --manipulator "M*s + B" --mode force --param Be=20 \
  --param Ke=2000 --param M=1 --param B=50 --param Q=3
expect_in "$WORK/err" "neither --env nor --manipulator uses 'Q'"
# An expression --param over another one.
hs 0 check-duality --env "Be + Ke/s" --manipulator "M*s + B" --mode force --param Be=20 \
  --param Ke=100*Be --param M=1 --param B=50 --json
expect_in "$WORK/out" '"reduced": "(20*s + 2000)/s"'
hs 2 check-duality --robot-mass 2 --env "Ke/s" --manipulator "M*s + B" --mode force --param Ke=1 --param M=1 --param B=1
hs 2 check-duality "$FIG5" --sample-rate 100

# Item 10: per-stage metrics in the run summary, text and JSON.
hs 0 run "$SRC/scenarios/peg_in_hole.json" --no-trace --json
"$PY" - "$WORK/out" <<'PY' || fail "stage_metrics in run --json"
import json, math, sys
r = json.load(open(sys.argv[1]))
m = r["stage_metrics"]
assert [e["stage"] for e in m] == [s["name"] for s in r["stages"]], m
assert all(abs(e["entered"] - s["entered"]) < 1e-12 for e, s in zip(m, r["stages"]))
press = m[1]["axes"][0]
assert press["mode"] == "force" and press["rms_position_error"] is None
# The contact overshoot of Fig. 13: about 21 N against the 10 N command.
assert 15 < press["peak_force"] < 30 and press["overshoot"] > 5, press
assert 0 < press["settling_time"] < 0.3, press
PY
hs 0 run "$SRC/scenarios/peg_in_hole.json" --no-trace
expect_in "$WORK/out" "metrics   stage 'press'"
expect_in "$WORK/out" "axis 1 force: F - Fm RMS"

finish
