#!/usr/bin/env bash
# CLI test of `hic-sim sweep`: determinism across -j, resume after a kill, shard union = whole
# sweep, merge refusing missing shards, bad sweep files named with their JSON pointers.
# Usage: test_sweep_cli.sh HIC_SIM SOURCE_DIR
source "$(dirname "$0")/../cli/cli_test_lib.sh" sweep "$1" "${2:-}"
SWEEP=$SRC/tests/sweep/fig5_small.json

# The table without wall_time (the one column that may differ between runs).
strip() { "$PY" "$SRC/tests/sweep/strip_wall_time.py" "$@"; }

# Determinism: the same rows whatever -j, in index order, CSV and JSON lines alike.
for j in 1 2 4; do
  expect_exit 0 "$SWEEP" -o "$WORK/j$j" -j "$j"
  strip "$WORK/j$j/results.csv" >"$WORK/j$j.csv"
  strip "$WORK/j$j/results.jsonl" >"$WORK/j$j.jsonl"
done
rows=$(($(wc -l <"$WORK/j1/results.csv") - 1))
[ "$rows" -eq 24 ] || fail "expected 24 rows, got $rows"
for j in 2 4; do
  cmp -s "$WORK/j1.csv" "$WORK/j$j.csv" || fail "-j $j CSV differs from -j 1: $(diff "$WORK/j1.csv" "$WORK/j$j.csv" | head -5)"
  cmp -s "$WORK/j1.jsonl" "$WORK/j$j.jsonl" || fail "-j $j JSON lines differ from -j 1"
done
"$PY" - "$WORK/j1/results.csv" <<'PY' || fail "result table checks"
import sys, pandas as pd
d = pd.read_csv(sys.argv[1])
assert list(d["index"]) == list(range(24)), "rows not in index order"
assert (d[d.M < 0].status == "invalid").all(), "M < 0 must be refused as invalid"
ok = d[d.M > 0]
assert (ok.status == "completed").all(), ok.status.tolist()
# Derived Be = B/6 and the force at the end Be*v_step (the Fig. 5 steady state, eq. 7).
assert ((ok.Be - ok.B / 6).abs() < 1e-12).all()
# (B = 30 only: with B = 10 the loop is too lightly damped to have settled after 2.8 s.)
settled = ok[ok.B == 30]
assert ((settled["final.F1"] - settled.Be * 0.1).abs() < 1e-3 * settled.Be).all(), settled["final.F1"].tolist()
assert ok.duality_ok.all() and ok.sampled_ok.all()
PY

# An existing table is not overwritten without --resume.
expect_exit 2 "$SWEEP" -o "$WORK/j1"
expect_in "$WORK/err" "results.csv exists: add --resume"

# Resume after a kill: a sweep killed outright keeps its finished rows; --resume completes it
# with the same table as an uninterrupted run.
# Each variant simulates 30 s (Fig. 5 made ten times longer), so that 480 variants outlast the
# 50 ms polls below on a loaded machine (of 3 s, they finished between two polls).
sed 's/"duration": 3.0/"duration": 30.0/' "$SRC/scenarios/fig5_resistive_position.json" >"$WORK/fig5_long.json"
big=$WORK/big.json
sed -e 's/"samples": 2/"samples": 40/' -e 's#\.\./\.\./scenarios/fig5_resistive_position.json#'"$WORK"'/fig5_long.json#' "$SWEEP" >"$big"
grep -q fig5_long "$big" || fail "the long sweep does not name the long scenario"
expect_exit 0 "$big" -o "$WORK/whole" -j 2
"$HIC_SIM" sweep "$big" -o "$WORK/killed" -j 2 >/dev/null 2>&1 &
pid=$!
for _ in $(seq 1 300); do
  [ -f "$WORK/killed/results.csv" ] && [ "$(wc -l <"$WORK/killed/results.csv")" -ge 40 ] && break
  sleep 0.05
done
kill -9 "$pid" 2>/dev/null
wait "$pid" 2>/dev/null
before=$(($(wc -l <"$WORK/killed/results.csv") - 1))
[ "$before" -lt 480 ] || fail "the sweep finished before it could be killed ($before rows)"
expect_exit 0 "$big" -o "$WORK/killed" -j 2 --resume
expect_in "$WORK/err" "already done"
strip "$WORK/whole/results.csv" >"$WORK/whole.csv"
strip "$WORK/killed/results.csv" >"$WORK/killed.csv"
cmp -s "$WORK/whole.csv" "$WORK/killed.csv" ||
  fail "resumed table differs: $(diff "$WORK/whole.csv" "$WORK/killed.csv" | head -5)"
strip "$WORK/whole/results.jsonl" >"$WORK/whole.jsonl"
strip "$WORK/killed/results.jsonl" >"$WORK/killed.jsonl"
cmp -s "$WORK/whole.jsonl" "$WORK/killed.jsonl" || fail "resumed JSON lines differ"
grep -q '"complete": true' "$WORK/killed/results.meta.json" || fail "resumed meta not complete"

# A resume of another sweep into the same directory is refused.
sed 's/"seed": 5/"seed": 6/' "$big" >"$WORK/other.json"
expect_exit 2 "$WORK/other.json" -o "$WORK/killed" --resume
expect_in "$WORK/err" "holds another sweep"

# Shards: the union of 0/3, 1/3, 2/3 merged is the whole sweep; a missing shard is named.
for i in 0 1 2; do expect_exit 0 "$SWEEP" --shard "$i/3" -o "$WORK/shards" -j 1; done
mkdir -p "$WORK/partial" && cp "$WORK"/shards/shard-0-of-3.* "$WORK"/shards/shard-2-of-3.* "$WORK/partial/"
expect_exit 2 merge "$WORK/partial"
expect_in "$WORK/err" "missing shard(s) 1 of 3"
expect_exit 0 merge "$WORK/shards"
strip "$WORK/shards/results.csv" >"$WORK/merged.csv"
cmp -s "$WORK/j1.csv" "$WORK/merged.csv" || fail "merged shards differ from the whole sweep"
strip "$WORK/shards/results.jsonl" >"$WORK/merged.jsonl"
cmp -s "$WORK/j1.jsonl" "$WORK/merged.jsonl" || fail "merged JSON lines differ"
expect_exit 2 "$SWEEP" --shard 3/3 -o "$WORK/x"
expect_in "$WORK/err" "expected I/N with 0 <= I < N"

# Bad sweep files: file, JSON pointer and message.
cd "$SRC/tests/sweep"
for f in bad/*.json; do
  expect_exit 2 "$f" -o "$WORK/bad"
  pointer=$("$PY" -c "import json,sys; print(json.load(open(sys.argv[1]))['pointer'])" "${f%.json}.expect")
  message=$("$PY" -c "import json,sys; print(json.load(open(sys.argv[1]))['message'])" "${f%.json}.expect")
  if [ -n "$pointer" ]; then expect_in "$WORK/err" "hic-sim: error: $f: $pointer: "; else expect_in "$WORK/err" "hic-sim: error: $f: "; fi
  expect_in "$WORK/err" "$message"
done
[ -e "$WORK/bad/results.csv" ] && fail "a bad sweep file left a results table"

expect_exit 0 --help
expect_in "$WORK/out" "Examples:"
finish
