#!/usr/bin/env bash
# CLI test of `hic-sim validate`. Usage: test_validate.sh HIC_SIM SOURCE_DIR
set -u
HIC_SIM=$1
SRC=$2
case $HIC_SIM in */*) HIC_SIM=$(cd "$(dirname "$HIC_SIM")" && pwd)/$(basename "$HIC_SIM") ;; esac
PY=/usr/bin/python3
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
failures=0

fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

expect_exit() {
  local want=$1; shift
  "$HIC_SIM" validate "$@" >"$WORK/out" 2>"$WORK/err"
  local got=$?
  [ "$got" -eq "$want" ] || fail "validate $* exited $got, expected $want; stderr: $(cat "$WORK/err")"
}

expect_in() {  # expect_in FILE TEXT
  grep -qF -- "$2" "$1" || fail "'$2' not in $1: $(cat "$1")"
}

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

if [ "$failures" -ne 0 ]; then
  echo "$failures failure(s)"
  exit 1
fi
echo "all validate CLI checks passed"
