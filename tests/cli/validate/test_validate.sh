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

expect_exit 0 --help
expect_in "$WORK/out" "Examples:"

finish
