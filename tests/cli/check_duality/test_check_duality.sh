#!/usr/bin/env bash
# CLI test of `hic-sim check-duality`. Usage: test_check_duality.sh HIC_SIM SOURCE_DIR
source "$(dirname "$0")/../cli_test_lib.sh" check-duality "$1" "${2:-}"
S=$SRC/scenarios

# check_json PYTHON-CONDITION: evaluated with `r` = the parsed --json output of the last run.
check_json() {
  "$PY" -c "
import json, sys, cmath
r = json.load(open('$WORK/out'))
ok = $1
sys.exit(0 if ok else 1)
" || fail "json condition failed: $1; output: $(cat "$WORK/out")"
}

# --- exit 0: dual designs (file form) ----------------------------------------------------------
for f in fig2_inertial fig2_resistive fig2_capacitive fig5_resistive_position fig6_capacitive_notch; do
  expect_exit 0 "$S/$f.json"
  expect_in "$WORK/out" "ok: 1 check"
done

# --- exit 1: the deliberately non-dual design ------------------------------------------------
expect_exit 1 "$S/nondual_capacitive_position.json"
expect_in "$WORK/out" "FAIL stage 'push', axis 1: capacitive environment requires force control"
expect_exit 1 "$S/nondual_capacitive_position.json" --json
# Ze = 20 + 2000/s, Zm = s + 40, position control: e = -Ze(0)/(Zm(0) + Ze(0)) -> -1 (eq. 7);
# poles: roots of s^2 + 60 s + 2000 = -30 +- j sqrt(1100).
check_json "r['ok'] is False and len(r['checks']) == 1"
check_json "abs(r['checks'][0]['steady_state_error'] - (-1.0)) < 1e-12"
check_json "r['checks'][0]['stage'] == 'push' and r['checks'][0]['axis'] == 1 and r['checks'][0]['mode'] == 'position'"
check_json "r['checks'][0]['environment']['impedance'] == 'Be + Ke/s' and r['checks'][0]['environment']['class'] == 'capacitive'"
check_json "r['checks'][0]['manipulator']['class'] == 'resistive' and r['checks'][0]['manipulator']['impedance'] == 'M*s + B'"
check_json "r['checks'][0]['dual'] is False and r['checks'][0]['realizable'] is True and r['checks'][0]['closed_loop_stable'] is True"
check_json "'stage \\'push\\', axis 1' in r['checks'][0]['reason'] and 'requires force control' in r['checks'][0]['reason']"
check_json "len(r['checks'][0]['poles']) == 2"
check_json "all(abs(complex(*p) - complex(-30, s * 1100 ** 0.5)) < 1e-9 for p, s in zip(sorted(r['checks'][0]['poles'], key=lambda p: p[1]), (-1, 1)))"

# --- --param overrides the file's parameters -----------------------------------------------------
# K = 0 turns Zm = M s + B + K/s resistive: non-dual against the resistive Me s + Be under
# position control, e = -Be/(B + Be) = -5/35.
expect_exit 1 "$S/fig5_resistive_position.json" --param K=0 --json
check_json "abs(r['checks'][0]['steady_state_error'] - (-5.0 / 35.0)) < 1e-12 and r['checks'][0]['manipulator']['class'] == 'resistive'"
expect_exit 0 "$S/fig5_resistive_position.json" --param K=100 --param B=10
expect_exit 2 "$S/fig5_resistive_position.json" --param Kx=1
expect_in "$WORK/err" "did you mean 'K'?"
expect_exit 2 "$S/fig5_resistive_position.json" --param K
expect_exit 2 "$S/fig5_resistive_position.json" --param K=1 --param K=2

# --- the command-line form -------------------------------------------------------------------
expect_exit 0 --env "Be + Ke/s" --manipulator "M*s + B" --mode force \
  --param Be=20 --param Ke=2000 --param M=1 --param B=40 --json
# Force control: e = -Zm(0)/(Zm(0) + Ze(0)) = 0 (eq. 9); poles of s^2 + 60 s + 2000 again.
check_json "r['ok'] is True and r['checks'][0]['stage'] is None and abs(r['checks'][0]['steady_state_error']) < 1e-12"
check_json "r['checks'][0]['reason'] == '' and r['checks'][0]['dual'] is True"
check_json "all(abs(abs(complex(*p)) - 2000 ** 0.5) < 1e-9 for p in r['checks'][0]['poles'])"
expect_exit 1 --env "20 + 2000/s" --manipulator "s + 40" --mode position
expect_in "$WORK/out" "capacitive environment requires force control"
# Improper Zrem: Zm = s^2 + s is not M s + proper (eqs. 16, 22).
expect_exit 1 --env "2*s + 5" --manipulator "s^2 + s + 1/s" --mode position --json
check_json "r['checks'][0]['realizable'] is False"

# --- exit 2: unreadable or invalid input ---------------------------------------------------------
expect_exit 2 "$WORK/missing.json"
expect_in "$WORK/err" "missing.json"
expect_exit 2 "$SRC/tests/scenario/broken/bad_impedance.json"
expect_in "$WORK/err" "/stages/0/axes/0/impedance: column 7:"
expect_exit 2 --env "Be + * Ke/s" --manipulator "s + 1" --mode force --param Be=1 --param Ke=1
expect_in "$WORK/err" "--env: column 6:"
expect_exit 2 --env "1/s" --manipulator "s + Bx" --mode force
expect_in "$WORK/err" "--manipulator: column 5:"
expect_exit 2 --env "1/s" --manipulator "s + 1" --mode forse
expect_in "$WORK/err" "did you mean 'force'?"
expect_exit 2 --env "1/s" --manipulator "s + 1"
expect_in "$WORK/err" "--mode"
expect_exit 2 "$S/fig5_resistive_position.json" --env "1/s"
expect_exit 2

# --- help ------------------------------------------------------------------------------------
expect_exit 0 --help
expect_in "$WORK/out" "Examples:"
expect_in "$WORK/out" "hic-sim check-duality --env"

finish
