#!/usr/bin/env bash
# CLI test of `hic-sim analyze`. Usage: test_analyze.sh HIC_SIM SOURCE_DIR
source "$(dirname "$0")/../cli_test_lib.sh" analyze "$1" "${2:-}"
FIG6=$SRC/scenarios/fig6_capacitive_notch.json
TOOL=$SRC/tests/analysis/scenarios/tool_resonance_port.json

# Fig. 6: stable at 1 kHz; the report names the loops and the verdict.
expect_exit 0 "$FIG6"
expect_in "$WORK/out" "v/v_e (eq. 13, sign corrected)"
expect_in "$WORK/out" "-11.0555 ± 24.7376j"
expect_in "$WORK/out" "sampled data at 1000 Hz (m_r = 1 kg): stable"

# Stable at 2 kHz, a named failure at 1 kHz (exit 1).
expect_exit 0 "$TOOL"
expect_exit 1 "$TOOL" --param rate=1000
expect_in "$WORK/out" "sampled-data instability: stable in continuous time but unstable at 1000 Hz"

# JSON for machines: the verdict and the closed-loop poles of Fig. 6.
expect_exit 0 "$FIG6" --json
$PY - "$WORK/out" <<'PYEOF' || fail "JSON report"
import json, sys
r = json.load(open(sys.argv[1]))
a = r["axes"][0]
assert r["ok"] is True and a["sampled_data"]["verdict"] == "stable", a["sampled_data"]
names = [t["name"] for t in a["transfer_functions"]]
assert names == ["F/F_m", "F/v_e", "v/v_e"], names
key = lambda z: (round(z.real, 6), z.imag)
poles = sorted((complex(*p) for p in a["transfer_functions"][0]["poles"]), key=key)
import numpy as np
# (M s^2 + Be s + Ke)(s^2 + w^2) + B s (s + w)^2, M = 1, Be = 20, Ke = 2000, B = 50, w = 60
ref = np.polyadd(np.polymul([1, 20, 2000], [1, 0, 3600]), np.polymul([50, 0], [1, 120, 3600]))
ref = sorted(np.roots(ref), key=key)
assert max(abs(p - q) for p, q in zip(poles, ref)) < 1e-8 * 100, (poles, ref)
PYEOF

# Frequency responses as CSV: the notch at w = 60 rad/s in v/v_e (grid through 60 exactly).
expect_exit 0 "$FIG6" --csv "$WORK/f.csv" --from 6 --to 600 --points 201
$PY - "$WORK/f.csv" <<'PYEOF' || fail "CSV notch"
import csv, sys, math
rows = list(csv.DictReader(open(sys.argv[1])))
assert len(rows) == 201
mid = rows[100]
assert abs(float(mid["omega"]) - 60) < 1e-9, mid["omega"]
notch = float(mid["grind.1.v/v_e.dB"])
assert notch < -150, notch                       # |v/v_e(j w)| ~ 0
assert float(rows[0]["grind.1.v/v_e.dB"]) > -1    # follows the slow motion
s = 1j * 6.0  # closed form of F/F_m = Ze/(Zm+Ze) at the first point
ze = 20 + 2000 / s; zm = s + 50 * (s + 60) ** 2 / (s * s + 3600)
ref = 20 * math.log10(abs(ze / (zm + ze)))
assert abs(float(rows[0]["grind.1.F/F_m.dB"]) - ref) < 1e-9, (rows[0]["grind.1.F/F_m.dB"], ref)
assert "grind.1.F/F_m.sampled.dB" in rows[0]
PYEOF

# Bad input: grid and file.
expect_exit 2 "$FIG6" --csv "$WORK/g.csv" --from 10 --to 1
expect_in "$WORK/err" "--from"
expect_exit 2 "$WORK/missing.json"


# The serial chain (PUMA from URDF, three task axes): each task axis as a port whose mass is
# the operational-space inertia Lambda_ii at the initial position (docs/serial-chain.md).
PUMA=$SRC/scenarios/puma_table_line.json
expect_exit 0 "$PUMA"
expect_in "$WORK/out" "scenario puma_table_line (serial_chain plant)"
expect_in "$WORK/out" "stage 'line', axis 3: force control"
finish
