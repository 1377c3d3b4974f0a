#!/usr/bin/env bash
# CLI test of `hic-sim validate`. Usage: test_validate.sh HIC_SIM SOURCE_DIR
source "$(dirname "$0")/../cli_test_lib.sh" validate "$1" "${2:-}"
# Every shipped scenario is valid, from any working directory (the schema is embedded).
cd "$WORK"
shipped=("$SRC"/scenarios/*.json)
expect_exit 0 "${shipped[@]}"
[ "$(grep -c '^ok ' "$WORK/out")" -eq "${#shipped[@]}" ] ||
  fail "expected ${#shipped[@]} 'ok' lines: $(cat "$WORK/out")"
[ -s "$WORK/err" ] && fail "stderr not empty: $(cat "$WORK/err")"

# Every broken scenario is rejected, naming the file and the pointer of its .expect.
for f in "$SRC"/tests/scenario/broken/*.json; do
  expect_exit 2 "$f"
  pointer=$("$PY" -c "import json,sys; print(json.load(open(sys.argv[1]))['pointer'])" "${f%.json}.expect")
  message=$("$PY" -c "import json,sys; print(json.load(open(sys.argv[1]))['message'])" "${f%.json}.expect")
  if [ -n "$pointer" ]; then
    expect_in "$WORK/err" "hic-sim: error: $f: $pointer: "
  else
    expect_in "$WORK/err" "hic-sim: error: $f: "
  fi
  expect_in "$WORK/err" "$message"
  [ -s "$WORK/out" ] && fail "validate $f printed on stdout: $(cat "$WORK/out")"
done

# A bad file among good ones: every file is still checked, the exit status is 2.
expect_exit 2 "$SRC/scenarios/fig2_inertial.json" "$SRC/tests/scenario/broken/unknown_key.json" \
  "$SRC/scenarios/fig6_capacitive_notch.json"
expect_in "$WORK/out" "ok $SRC/scenarios/fig2_inertial.json"
expect_in "$WORK/out" "ok $SRC/scenarios/fig6_capacitive_notch.json"
expect_in "$WORK/err" "(did you mean 'transitions'?)"

expect_exit 2 "$WORK/missing.json"
expect_in "$WORK/err" "missing.json: cannot open the file"
expect_exit 2 "$WORK"
expect_exit 2  # no file: usage error

# Issue 11 item 3: what `run` refuses, `validate` refuses, and both name FILE: POINTER: (the
# checks made only when the simulation is built: Zm realisation, Ze split, velocity commands).
for f in "$SRC"/tests/cli/validate/unrunnable/*.json; do
  pointer=$("$PY" -c "import json,sys; print(json.load(open(sys.argv[1]))['pointer'])" "${f%.json}.expect")
  message=$("$PY" -c "import json,sys; print(json.load(open(sys.argv[1]))['message'])" "${f%.json}.expect")
  expect_exit 2 "$f"
  expect_in "$WORK/err" "hic-sim: error: $f: $pointer: "
  expect_in "$WORK/err" "$message"
  "$HIC_SIM" run --no-trace "$f" >/dev/null 2>"$WORK/run_err"
  rc=$?
  [ "$rc" -eq 2 ] || fail "run $f exited $rc, expected 2"
  cmp -s "$WORK/err" "$WORK/run_err" || fail "run and validate differ on $f: $(cat "$WORK/run_err")"
done

# --json: one report on stdout, the error in it with its place; errors still on stderr.
expect_exit 2 --json "$SRC/scenarios/fig2_inertial.json" "$SRC/tests/cli/validate/unrunnable/zm_without_mass.json"
"$PY" - "$WORK/out" <<'PYEOF' || fail "validate --json report: $(cat "$WORK/out")"
import json, sys
r = json.load(open(sys.argv[1]))
assert r["ok"] is False, r
assert [f["ok"] for f in r["files"]] == [True, False], r
e = r["files"][1]["error"]
assert e["pointer"] == "/stages/0/axes/0/impedance" and "cannot be realised" in e["message"], e
assert r["files"][0]["error"] is None
PYEOF
expect_in "$WORK/err" "cannot be realised"

# '-' is standard input; -q prints nothing for a valid file.
"$HIC_SIM" validate - <"$SRC/scenarios/fig2_inertial.json" >"$WORK/out" 2>"$WORK/err" || fail "validate -"
expect_in "$WORK/out" "ok -"
"$HIC_SIM" validate - <"$SRC/tests/cli/validate/unrunnable/zm_improper.json" >"$WORK/out" 2>"$WORK/err"
expect_in "$WORK/err" "hic-sim: error: <stdin>: /stages/0/axes/0/impedance: "
expect_exit 0 -q "$SRC/scenarios/fig2_inertial.json"
[ -s "$WORK/out" ] && fail "validate -q printed: $(cat "$WORK/out")"
expect_exit 0 -v "$SRC/scenarios/fig2_inertial.json"
expect_in "$WORK/err" "building the simulation"
expect_exit 0 --version
expect_in "$WORK/out" "hic-sim "

expect_exit 0 --help
expect_in "$WORK/out" "Examples:"

finish
