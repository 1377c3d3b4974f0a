#!/usr/bin/env bash
# CLI test: `hic-sim run` of a URDF scenario opens the URDF file once (issue 20): the loader
# reads and parses it, and the compiled model hands that parse to the design checks and the
# plant. Counted with strace; skipped (exit 77) where strace cannot trace.
# Usage: test_urdf_read_once.sh HIC_SIM SOURCE_DIR
source "$(dirname "$0")/../cli_test_lib.sh" run "$1" "${2:-}"
cd "$WORK"
if ! command -v strace >/dev/null || ! strace -f -o /dev/null true 2>/dev/null; then
  echo "SKIP: strace cannot trace here"
  exit 77
fi

# count_opens SCENARIO URDF: sets $opens, the number of successful open(at) calls of URDF
# during a short run (0.05 s: it ends completed, failed, or with the end time reached while a
# guard waits: exit 0, 1 or 4, docs/reliability.md).
count_opens() {
  local name
  name=$(basename "$1" .json)
  # A short copy of the shipped scenario, its URDF named by an absolute path.
  "$PY" - "$1" "$2" "$name.json" <<'PYTHON' || fail "cannot write a copy of $1"
import json, sys
s = json.load(open(sys.argv[1]))
s["duration"] = 0.05
s["plant"]["urdf"] = sys.argv[2]
json.dump(s, open(sys.argv[3], "w"))
PYTHON
  strace -f -qq -e trace=open,openat -o "$name.strace" "$HIC_SIM" run "$name.json" --no-trace \
    >"$name.out" 2>"$name.err"
  local rc=$?
  [ "$rc" -le 1 ] || [ "$rc" = 4 ] || fail "run $name exited $rc: $(cat "$name.err")"
  opens=$(grep -F "$2" "$name.strace" | grep -vc ENOENT)
}

for case in peg_in_hole_urdf:rp_arm puma_table_line:puma560; do
  scenario=$SRC/scenarios/${case%%:*}.json
  urdf=$SRC/models/${case##*:}.urdf
  count_opens "$scenario" "$urdf"
  [ "$opens" = 1 ] || fail "${case%%:*}: the URDF was opened $opens times, expected once"
done
finish
