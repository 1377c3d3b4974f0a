#!/usr/bin/env bash
# Usage: test_limits.sh HIC_SIM SOURCE_DIR. Each hostile input is built here (deep nesting is
# generated, not stored) and must give exit 2 and a message naming the place, never a crash
# (exit >= 128), an uncaught exception or "internal error".
source "$(dirname "$0")/../cli_test_lib.sh" validate "$@"

# run SUBCOMMAND ARGS...: like expect_exit but for any subcommand; sets $got.
run() {
  "$HIC_SIM" "$@" >"$WORK/out" 2>"$WORK/err"
  got=$?
}
# expect2 TEXT SUBCOMMAND ARGS...: exit 2 and TEXT in the message.
expect2() {
  local text=$1
  shift
  run "$@"
  [ "$got" -eq 2 ] || fail "$1 exited $got, expected 2; stderr: $(head -c 500 "$WORK/err")"
  expect_in "$WORK/err" "$text"
}
# scenario NAME PYTHON: writes $WORK/NAME.json from fig2_capacitive.json changed by PYTHON (d).
scenario() {
  "$PY" - "$SRC/scenarios/fig2_capacitive.json" "$WORK/$1.json" "$2" <<'PYEOF'
import json, sys
d = json.load(open(sys.argv[1]))
exec(sys.argv[3])
open(sys.argv[2], "w").write(d if isinstance(d, str) else json.dumps(d))
PYEOF
}

# Class 1: nesting depth.
# (one argument holds at most 128 KiB: 60,000 levels; the unit tests go to 10^5 and 10^6)
deep=$("$PY" -c 'print("(" * 60000 + "s" + ")" * 60000)')
expect2 "column 101: parentheses nested more than 100 deep" check-duality --env "$deep" \
  --manipulator "s" --mode position
signs=$("$PY" -c 'print("-" * 130000 + "s")')
run check-duality --env "$signs" --manipulator "s + 1" --mode position
[ "$got" -le 2 ] || fail "130,000 '-' signs: exit $got"
scenario deep_number 'd["duration"] = "(" * 100000 + "1" + ")" * 100000'
expect2 "deep_number.json: /duration: column 101: parentheses nested" validate "$WORK/deep_number.json"
"$PY" -c 'print("{\"parameters\": {\"a\": " + "[" * 1000000 + "]" * 1000000 + "}}")' >"$WORK/deep_array.json"
expect2 "deep_array.json: invalid JSON at line 1, column 84: arrays and objects nested more than 64 deep" \
  validate "$WORK/deep_array.json"
scenario long_name 'd["name"] = "n" * 500000'
expect2 "long_name.json: /name: a scenario name has at most 100 characters, got 500000" \
  validate "$WORK/long_name.json"

# Class 2: third-party exceptions.
scenario long_parameter 'd["parameters"]["p" * 150] = 1.0'
expect2 "/parameters/$(printf 'p%.0s' $(seq 150)): parameter name" validate "$WORK/long_parameter.json"
expect_in "$WORK/err" "at most 100 characters, got 150"
scenario long_latch 'd["stages"][0]["latch"] = {"l" * 150: "t"}'
expect2 "/stages/0/latch/" validate "$WORK/long_latch.json"
expect_in "$WORK/err" "at most 100 characters"
scenario overflow 'd = json.dumps(d, indent=1).replace("\"duration\": " + json.dumps(d["duration"]), "\"duration\": 1e309")'
line=$(grep -n '"duration": 1e309' "$WORK/overflow.json" | cut -d: -f1)
expect2 "overflow.json: invalid JSON at line $line, column 14: number 1e309 is outside the range of a double" \
  validate "$WORK/overflow.json"

# Class 3: integers out of range.
scenario every 'd["output"] = {"every": 4294967296}'
expect2 "/output/every: must be an integer from 1 to 1000000, got 4294967296" validate "$WORK/every.json"
scenario seed 'd["seed"] = 18446744073709551615'
expect2 "/seed: must be an integer from 0 to 9223372036854775807" validate "$WORK/seed.json"

# Class 4 (input size): a path naming an endless device is refused at the size bound, not read
# until memory runs out; the limit also applies to a sweep file and a URDF.
expect2 "/dev/zero: the file is larger than 64 MiB" validate /dev/zero

# Class 4: super-linear work. 1,500 chained parameters, and a degree-1024 impedance.
scenario chain 'd["parameters"].update({f"p{i}": f"p{i + 1} + 1" for i in range(1500)}); d["parameters"]["p1500"] = 1.0'
start=$(date +%s%N)
run validate "$WORK/chain.json"
elapsed_ms=$((($(date +%s%N) - start) / 1000000))
[ "$got" -eq 0 ] || fail "a chain of 1,500 parameters: exit $got: $(head -c 300 "$WORK/err")"
[ "$elapsed_ms" -lt 20000 ] || fail "a chain of 1,500 parameters took $elapsed_ms ms"
scenario cycle 'd["parameters"].update({f"p{i}": f"p{(i + 1) % 1500} + 1" for i in range(1500)})'
expect2 "depends, through other parameters, on itself" validate "$WORK/cycle.json"
expect2 "--env: column 11: the power has degree 1024; at most 64 is allowed" check-duality \
  --env "(s^32 + 1)^32" --manipulator "s" --mode position

# Class 9: option errors name the option; diff --json on bytes that are not UTF-8.
expect2 "--mode 'Force': unknown control mode 'Force'" check-duality --env "s" --manipulator "1" \
  --mode Force
printf 't,stage,x1\n0,a\377,1\n0.1,b,2\n' >"$WORK/a.csv"
printf 't,stage,x1\n0,a\377,1\n0.1,c,2\n' >"$WORK/b.csv"
expect2 "--atol nan: must be a finite number >= 0" diff "$WORK/a.csv" "$WORK/b.csv" --atol nan
expect2 "--rtol -1: must be a finite number >= 0" diff "$WORK/a.csv" "$WORK/b.csv" --rtol -1
expect2 "--ignore '': expected a column name" diff "$WORK/a.csv" "$WORK/b.csv" --ignore ''
expect2 "--tol 'x1=nan': ATOL 'nan' must be a finite number >= 0" diff "$WORK/a.csv" \
  "$WORK/b.csv" --tol x1=nan
run diff "$WORK/a.csv" "$WORK/b.csv" --json
[ "$got" -eq 1 ] || fail "diff --json with byte 0xFF: exit $got: $(head -c 300 "$WORK/err")"
"$PY" -c 'import json, sys; r = json.load(open(sys.argv[1])); assert not r["same"]' "$WORK/out" ||
  fail "diff --json with byte 0xFF: not valid JSON: $(head -c 300 "$WORK/out")"

# Every exit-2 message names the file and a JSON pointer, a column or a line (the document as a
# whole, pointer "", is named in words: "... in the scenario").
for file in "$SRC"/tests/scenario/broken/*.json "$SRC"/tests/fuzz/corpus/scenario/*; do
  run validate "$file"
  [ "$got" -le 2 ] || fail "$(basename "$file"): exit $got: $(head -c 300 "$WORK/err")"
  grep -q "internal error" "$WORK/err" && fail "$(basename "$file"): $(cat "$WORK/err")"
  if [ "$got" -eq 2 ]; then
    grep -qE "^hic-sim: error: $file: (/[^:]*: |invalid JSON at line [0-9]+, column [0-9]+: |.* in the scenario)" \
      "$WORK/err" || fail "$(basename "$file"): names no place: $(head -c 300 "$WORK/err")"
  fi
done

finish
