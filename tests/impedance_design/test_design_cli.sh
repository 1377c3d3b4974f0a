#!/usr/bin/env bash
# CLI test of `hic-sim design`. Usage: test_design_cli.sh HIC_SIM SOURCE_DIR
source "$(dirname "$0")/../cli/cli_test_lib.sh" design "$1" "${2:-}"
cd "$WORK"
D=$SRC/scenarios/designs

# The shipped position design: a feasible choice (exit 0), its chart in three formats, a
# scenario that runs, a report that says what was chosen.
expect_exit 0 "$D/position_resistive_range.json" -o pos -j 2
for f in svg png pdf; do
  [ -s pos/position_resistive_range.$f ] || fail "no chart pos/position_resistive_range.$f"
done
expect_in "$WORK/out" "chosen: B = "
expect_in "$WORK/out" "verification by simulation"
"$HIC_SIM" run pos/position_resistive_range.scenario.json -o run.csv >/dev/null ||
  fail "the designed scenario does not run"
$PY - pos/position_resistive_range.report.json <<'PY' || fail "report.json"
import json, sys
r = json.load(open(sys.argv[1]))
assert r["best"] is not None, r
assert len(r["best"]["environments"]) == 4, r["best"]["environments"]
assert all(e["feasible"] for e in r["best"]["environments"])
assert r["grid"]["candidates"] == 3600
PY

# --json prints the same report; nothing else on stdout.
expect_exit 0 "$D/position_resistive_range.json" -o pos2 --json --no-verify --format svg
$PY -c "import json,sys; r=json.load(open(sys.argv[1])); assert r['verification']==[]" "$WORK/out" ||
  fail "--json is not the report"

# Three free parameters: the optimiser, then the chart's (B, K) plane through its M.
expect_exit 0 "$D/position_resistive_mass_damping_stiffness.json" -o three --json --format svg -j 2
$PY - "$WORK/out" three/position_resistive_mass_damping_stiffness.scenario.json <<'PY' || fail "three"
import json, sys
r = json.load(open(sys.argv[1]))
assert r["search"]["method"] == "optimize" and 0 < r["search"]["evaluations"] <= 3000, r["search"]
assert [f["name"] for f in r["free"]] == ["B", "K", "M"], r["free"]
best = r["best"]
assert all(e["feasible"] for e in best["environments"])
assert set(r["grid"]["through"]) == {"M"}, r["grid"]
assert all(v["agrees"] for v in r["verification"]) and len(r["verification"]) == 4
params = json.load(open(sys.argv[2]))["parameters"]
assert [params[n] for n in "BKM"] == [best[n] for n in "BKM"], params
PY
[ -s three/position_resistive_mass_damping_stiffness.svg ] || fail "no chart for three"
grep -q "through M = " three/position_resistive_mass_damping_stiffness.svg ||
  fail "the chart's title does not name the plane"

# No feasible design: exit 1, and no scenario written.
$PY - "$D/position_resistive_range.json" infeasible.json "$SRC" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
d["scenario"] = sys.argv[3] + "/scenarios/fig5_resistive_position.json"
d["constraints"]["max_settling_time"] = 1e-4
json.dump(d, open(sys.argv[2], "w"))
PY
expect_exit 1 infeasible.json -o none --no-chart
expect_in "$WORK/out" "NO FEASIBLE DESIGN"
[ ! -e none/position_resistive_range.scenario.json ] || fail "a scenario was written for no design"

# Invalid input: exit 2 with the file and the JSON pointer.
$PY - "$D/position_resistive_range.json" bad.json "$SRC" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
d["scenario"] = sys.argv[3] + "/scenarios/fig5_resistive_position.json"
d["free"][0]["name"] = "Bee"
json.dump(d, open(sys.argv[2], "w"))
PY
expect_exit 2 bad.json -o bad
expect_in "$WORK/err" "bad.json: /free/0/name: the scenario has no parameter 'Bee'"
expect_exit 2 missing.json
expect_exit 0 --version
expect_in "$WORK/out" "hic-sim "
# '-' reads the design from standard input (its scenario path relative to the directory).
"$HIC_SIM" design - -o stdin --no-verify --no-chart -q <bad.json >/dev/null 2>"$WORK/err"
[ $? -eq 2 ] || fail "design - did not exit 2 for bad.json"
expect_in "$WORK/err" "<stdin>: /free/0/name"
finish
