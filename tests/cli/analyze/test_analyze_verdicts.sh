#!/usr/bin/env bash
# CLI test of `hic-sim analyze` verdicts (issue 11): a conserved hidden mode is marginally
# stable, not "blows up" (item 1); joint-space controllers get their own analysis, never an
# empty "every stage and axis is stable" (item 4); JSON coefficients highest power first, round
# trip through scipy.signal (item 5). Usage: test_analyze_verdicts.sh HIC_SIM SOURCE_DIR
source "$(dirname "$0")/../cli_test_lib.sh" analyze "$1" "${2:-}"
WALL=$SRC/tests/analysis/scenarios/spring_wall_position.json
VSMFC=$SRC/scenarios/vsmfc_free_space.json
CT=$SRC/scenarios/computed_torque_free_space.json
FIG5=$SRC/scenarios/fig5_resistive_position.json

# Item 1: the issue's spring wall: marginally stable at 1 kHz, with rate and stiffness edges.
expect_exit 0 "$WALL"
expect_in "$WORK/out" "sampled data at 1000 Hz (m_r = 1 kg): marginally stable"
expect_in "$WORK/out" "smallest stable sample rate"
grep -q "blows up" "$WORK/out" && fail "spring wall: 'blows up' reported"

# Item 4: VSMFC and computed torque: the loops that can be analysed, and what cannot.
expect_exit 0 "$VSMFC"
expect_in "$WORK/out" "reference model (3a): s^2 + 20 s + 100, poles (rad/s) -10, -10: stable"
expect_in "$WORK/out" "sliding dynamics on s = 0 (6): s + 20"
expect_in "$WORK/out" "reaching condition s_i ds_i/dt <= -eta_i |s_i| can be met"
expect_in "$WORK/out" "not analysed"
grep -q "every stage and axis" "$WORK/out" && fail "vsmfc: claims every stage and axis is stable"
grep -q "D_ii(x0) = ()" "$WORK/out" && fail "vsmfc: empty effective masses"
expect_exit 0 "$CT"
expect_in "$WORK/out" "error dynamics: s^2 + 20 s + 100"
# A Kp so high that the held torque destabilises the sampled error loop: with ZOH the
# characteristic polynomial is z^2 - (2 - Kd T - Kp T^2/2) z + (1 - Kd T + Kp T^2/2), whose
# constant term exceeds 1 when Kp > 2 Kd/T = 40000 1/s^2 (Kd 20, 1 kHz); the continuous poles
# stay stable. 50000 fails, 30000 passes.
expect_exit 1 "$CT" --param Kp=50000
expect_in "$WORK/out" ">= 1: NOT stable"
expect_in "$WORK/out" "joint-space verdict: FAILED"
expect_exit 0 "$CT" --param Kp=30000
expect_exit 0 "$VSMFC" --json
$PY - "$WORK/out" <<'PYEOF' || fail "joint-space JSON"
import json, sys
r = json.load(open(sys.argv[1]))
j = r["joint_space"]
assert r["ok"] is True and r["axes"] == [] and j["controller"] == "vsmfc", r
assert j["reaching_condition"]["ok"] is True
assert [l["stable"] for l in j["joints"][0]["loops"]] == [True, True]
assert j["not_analysed"]
PYEOF

# Item 5: coefficients highest power first; scipy.signal's poles of tf(num, den) equal the
# report's poles, and its frequency response equals the closed form of the transfer function.
expect_exit 0 "$FIG5" --json
$PY - "$WORK/out" <<'PYEOF' || fail "scipy round trip"
import json, sys
import numpy as np
from scipy import signal
r = json.load(open(sys.argv[1]))
assert r["coefficient_order"] == "highest power first"
key = lambda z: (round(z.real, 6), round(z.imag, 6))
n = 0
for a in r["axes"]:
    for t in a["transfer_functions"]:
        assert t["coefficient_order"] == "highest power first"
        sys_ = signal.TransferFunction(t["numerator"], t["denominator"])
        mine = sorted((complex(*p) for p in t["poles"]), key=key)
        theirs = sorted(np.roots(t["denominator"]), key=key)
        assert len(mine) == len(theirs) and max(abs(p - q) for p, q in zip(mine, theirs)) < 1e-8 * max(1, max(abs(p) for p in mine)), (t["name"], mine, theirs)
        assert np.allclose(sorted(sys_.poles, key=key), theirs)
        # Fig. 5: v/v_m = Zm/(Zm+Ze), Zm = M s + B + K/s, Ze = Me s + Be (eq. 10 corrected)
        if t["name"] == "v/v_m":
            w, h = signal.freqresp(sys_, w=[0.5, 5.0, 50.0])
            p = r["axes"][0]
            s = 1j * np.array([0.5, 5.0, 50.0])
            ref = np.polyval(t["numerator"], s) / np.polyval(t["denominator"], s)
            assert np.allclose(h, ref, rtol=1e-12), (h, ref)
        n += 1
assert n >= 2, n
PYEOF
# Fig. 5 by hand, highest power first: v/v_m = (M s^2 + B s + K)/((M+Me) s^2 + (B+Be) s + K)
# with M 1, B 30, K 300, Me 2, Be 5 (eq. 10 corrected, docs/paper-errata.md).
$PY - "$WORK/out" <<'PYEOF' || fail "Fig. 5 coefficients"
import json, sys
r = json.load(open(sys.argv[1]))
t = [t for t in r["axes"][0]["transfer_functions"] if t["name"] == "v/v_m"][0]
num, den = t["numerator"], t["denominator"]
scale = den[0] / 3.0
assert all(abs(a / scale - b) < 1e-9 * abs(b) for a, b in zip(den, [3, 35, 300])) and len(den) == 3, den
assert all(abs(a / scale - b) < 1e-9 * abs(b) for a, b in zip(num, [1, 30, 300])) and len(num) == 3, num
PYEOF

finish
