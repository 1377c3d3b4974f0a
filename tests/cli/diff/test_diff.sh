#!/usr/bin/env bash
# CLI test of `hic-sim diff`. Usage: test_diff.sh HIC_SIM SOURCE_DIR
source "$(dirname "$0")/../cli_test_lib.sh" diff "$1" "${2:-}"
cd "$WORK"
printf 't,stage,x1,F1\n0,free,0,0\n0.5,free,0.25,1e-12\n1,contact,0.5,-2e-12\n' >expected.csv
printf 't,stage,x1,F1\n0,free,0,0\n0.5,free,0.25,1e-12\n1,contact,0.5,-2e-12' >same.csv
# F1 off by 1e-3 at t = 0.5 s: outside the default tube (1e-9 + 1e-6 * 3e-12).
printf 't,stage,x1,F1\n0,free,0,0\n0.5,free,0.25,0.001\n1,contact,0.5,-2e-12\n' >force.csv
printf 't,stage,x1,F1\n0,free,0\n' >ragged.csv
: >empty.csv
printf 't,stage,x1,F1\n0,free,0,0\n0.25,free,0.125,0.5e-12\n0.5,free,0.25,1e-12\n0.75,free,0.375,-0.5e-12\n1,contact,0.5,-2e-12\n' >fine.csv

# 0: same within tolerance (the missing final newline does not matter).
expect_exit 0 expected.csv same.csv
expect_in out "SAME within tolerance: 4 columns, 3 rows"

# 1: different, with the failing column, its first failure and the verdict.
expect_exit 1 expected.csv force.csv
expect_in out "F1      FAIL"
expect_in out "line 3, t 0.5 s, stage free: expected 1e-12, actual 0.001"
expect_in out "DIFFERENT: 1 of 4 columns outside tolerance"

# --tol widens one column's tube and changes the verdict; --atol does the same for all.
expect_exit 0 expected.csv force.csv --tol F1=1e-3
expect_exit 1 expected.csv force.csv --tol F1=9e-4
expect_exit 0 --tol F1=0,400000000 expected.csv force.csv   # rtol * range = 1.2e-3
expect_exit 0 expected.csv force.csv --atol 1e-3
expect_exit 0 expected.csv force.csv --ignore F1

# --json is valid JSON carrying the verdict.
expect_exit 1 expected.csv force.csv --json
$PY -c 'import json,sys; r=json.load(sys.stdin); assert r["same"] is False; c=[c for c in r["columns"] if c["name"]=="F1"][0]; assert c["passed"] is False and c["first_failure"]["line"]==3, c' <out 2>&1 \
  || fail "--json output is not the expected JSON: $(cat out)"
expect_exit 0 expected.csv same.csv --json
$PY -c 'import json,sys; assert json.load(sys.stdin)["same"] is True' <out 2>&1 || fail "--json same: $(cat out)"

# Row counts differ unless interpolating; the fine trace is linear between the coarse samples
# except F1 (its interpolated value matches to round-off, far inside the tube).
expect_exit 1 expected.csv fine.csv
expect_in out "expected has 3 rows, actual has 5"
expect_exit 0 expected.csv fine.csv --interpolate
expect_in out "interpolated onto the expected times"

# 1: missing and extra columns.
printf 't,stage,x1,Fm1\n0,free,0,0\n0.5,free,0.25,1e-12\n1,contact,0.5,-2e-12\n' >renamed.csv
expect_exit 1 expected.csv renamed.csv
expect_in out "missing in actual: F1"
expect_in out "extra in actual: Fm1"

# 2: unreadable input, naming the file and the line.
expect_exit 2 expected.csv does-not-exist.csv
expect_in err "does-not-exist.csv: cannot open trace"
expect_exit 2 expected.csv ragged.csv
expect_in err "ragged.csv: line 2, column 'F1': row has 3 fields, the header has 4"
expect_exit 2 empty.csv expected.csv
expect_in err "empty.csv: empty file"

# 2: bad options.
expect_exit 2 expected.csv same.csv --tol F1
expect_in err "--tol 'F1': expected COL=ATOL[,RTOL]"
expect_exit 2 expected.csv same.csv --tol F1=abc
expect_in err "ATOL 'abc' is not a number"
expect_exit 2 expected.csv same.csv --tol F2=1
expect_in err "did you mean 'F1'?"
expect_exit 2 expected.csv same.csv --atol -1
expect_exit 2 expected.csv same.csv --ignore nope
expect_exit 2 expected.csv

# --help shows an example and the exit codes.
expect_exit 0 --help
expect_in out "hic-sim diff golden/peg.csv out/peg.csv"
expect_in out "Exit status: 0 same within tolerance, 1 different, 2 unreadable input"

finish
