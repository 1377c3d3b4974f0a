#!/usr/bin/env bash
# Every scenario in scenarios/ has a golden trace in tests/golden/, and every golden has a
# scenario: a new scenario without a golden fails the suite, and so does an orphan golden.
set -euo pipefail
src=$1
status=0
for s in "$src"/scenarios/*.json; do
  n=$(basename "$s" .json)
  [ -f "$src/tests/golden/$n.csv" ] || { echo "scenario $n has no golden trace tests/golden/$n.csv"; status=1; }
done
for g in "$src"/tests/golden/*.csv; do
  n=$(basename "$g" .csv)
  [ -f "$src/scenarios/$n.json" ] || { echo "golden $n.csv has no scenario scenarios/$n.json"; status=1; }
done
[ $status -eq 0 ] && echo "ok: $(ls "$src"/scenarios/*.json | wc -l) scenarios, each with its golden"
exit $status
