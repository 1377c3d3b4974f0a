#!/usr/bin/env bash
# `hic-sim run` performs the checks of check-duality before integrating (issue 11, item 2):
# failures are warnings in the summary (text and --json) and the run goes on; --strict refuses
# with exit 1; the summary names the checks that passed. And check-duality on the spring wall
# of item 1 passes the sampled-data check (marginally stable), failing only on duality.
# Usage: test_run_design_checks.sh HIC_SIM SOURCE_DIR
source "$(dirname "$0")/../cli_test_lib.sh" run "$1" "${2:-}"
NONDUAL=$SRC/scenarios/nondual_capacitive_position.json
FIG5=$SRC/scenarios/fig5_resistive_position.json
TOOL=$SRC/tests/analysis/scenarios/tool_resonance_port.json
WALL=$SRC/tests/analysis/scenarios/spring_wall_position.json

# A dual, stable design: every check passed, no design warning.
expect_exit 0 "$FIG5" --no-trace
expect_in "$WORK/out" "checks    passed: dual, realizable, closed loop stable, stable at 1000 Hz"
grep -q "design check" "$WORK/out" && fail "fig5: a design warning"

# Non-dual: a warning naming the axis and the rule, the run completes.
expect_exit 0 "$NONDUAL" --no-trace
expect_in "$WORK/out" "checks    passed: realizable, closed loop stable, stable at 1000 Hz"
expect_in "$WORK/out" "checks    FAILED: dual"
expect_in "$WORK/out" "warning   design check: stage 'push', axis 1: capacitive environment requires force control"
expect_in "$WORK/out" "outcome   completed"
expect_exit 0 "$NONDUAL" --no-trace --json
$PY - "$WORK/out" <<'PYEOF' || fail "run --json design checks"
import json, sys
r = json.load(open(sys.argv[1]))
d = r["design_checks"]
assert d["ok"] is False and d["failed"] == ["dual"], d
assert "closed loop stable" in d["passed"], d
assert any(w.startswith("design check: stage 'push', axis 1") for w in r["warnings"]), r["warnings"]
assert r["ok"] is True
PYEOF

# --strict refuses before integrating: exit 1, the reason on stderr, no trace written.
expect_exit 1 "$NONDUAL" --strict -o "$WORK/nondual.csv"
expect_in "$WORK/err" "design check failed: stage 'push', axis 1"
[[ -e "$WORK/nondual.csv" ]] && fail "--strict wrote a trace"
expect_exit 0 "$FIG5" --strict --no-trace

# A sampled-data failure (1 kHz, edge near 1250 Hz) is a warning too, and --strict refuses it.
expect_exit 1 "$TOOL" --param rate=1000 --strict --no-trace
expect_in "$WORK/err" "sampled-data instability"

# The spring wall of item 1: run passes the sampled-data check (marginally stable).
expect_exit 0 "$WALL" --no-trace
expect_in "$WORK/out" "checks    passed: realizable, closed loop stable, stable at 1000 Hz"

# check-duality on the same file: the sampled column says yes; only duality fails.
SUBCOMMAND=check-duality
expect_exit 1 "$WALL" --json
$PY - "$WORK/out" <<'PYEOF' || fail "check-duality spring wall"
import json, sys
c = json.load(open(sys.argv[1]))["checks"][0]
assert c["dual"] is False and c["closed_loop_stable"] is True, c
s = c["sampled_data"]
assert s["verdict"] == "marginally stable" and s["stable"] is True, s
assert abs(s["hidden_spectral_radius"] - 1) < 1e-9 and s["spectral_radius"] < 1, s
PYEOF

finish
