#!/usr/bin/env bash
# Every column of the traces `run` writes (port, arm with surface, VSMFC, computed torque) is
# documented in docs/trace-format.md, and the `contact` codes of its table are the ones the
# trace holds when the run summary reports each contact mode (issue 11, item 12).
# Usage: test_trace_columns_documented.sh HIC_SIM SOURCE_DIR
source "$(dirname "$0")/../cli_test_lib.sh" run "$1" "${2:-}"
DOC=$SRC/docs/trace-format.md

for f in fig5_resistive_position peg_in_hole vsmfc_free_space computed_torque_free_space; do
  expect_exit 0 "$SRC/scenarios/$f.json" -o "$WORK/$f.csv"
  cp "$WORK/out" "$WORK/$f.summary"
  $PY - "$WORK/$f.csv" "$DOC" "$WORK/$f.summary" "$f" <<'PYEOF' || fail "$f: trace columns vs docs"
import csv, re, sys
rows = list(csv.reader(open(sys.argv[1])))
doc = open(sys.argv[2]).read()
header = rows[0]
missing = []
for name in header:
    stem = re.sub(r"\d+$", "", name)
    # documented as `name`, or as `stem{i}` for per-axis columns
    if f"`{name}`" not in doc and f"`{stem}{{i}}`" not in doc:
        missing.append(name)
assert not missing, f"undocumented columns: {missing}"
if "contact" in header:
    # the table: | code | `name` | ...
    codes = {m.group(2): int(m.group(1)) for m in re.finditer(r"^\| (\d+) \| `(\w+)` \|", doc, re.M)}
    assert len(codes) == 8, codes
    c, t = header.index("contact"), header.index("t")
    data = [(float(r[t]), float(r[c])) for r in rows[1:]]
    assert all(v in codes.values() for _, v in data), set(v for _, v in data)
    # summary: "contact   <face>/<friction> at <time> s": the trace holds that face's code
    # from the next written row until the next event
    events = [(float(m.group(2)), m.group(1)) for m in
              re.finditer(r"^contact\s+(\w+)/\w+ at (\S+) s", open(sys.argv[3]).read(), re.M)]
    assert events or sys.argv[4] != "peg_in_hole", "no contact events in the summary"
    checked = 0
    for k, (time, face) in enumerate(events):
        end = events[k + 1][0] if k + 1 < len(events) else float("inf")
        inside = [v for tt, v in data if time < tt < end]
        if inside:
            assert inside[0] == codes[face] or face not in codes, (time, face, inside[0])
            checked += 1
    assert checked >= 2 or not events, checked
PYEOF
done

finish
