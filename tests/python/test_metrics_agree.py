# One metrics definition (docs/metrics.md) behind one run pipeline: for every shipped scenario,
# `hic-sim run --json`, hicsim.run(...) and the row of a one-variant sweep give the same stage
# metrics, bit for bit (NaN is null in all three), and the same design-check verdicts.
import json

import pytest

import hicsim
from conftest import SCENARIOS, cli, cli_json

SHIPPED = sorted(p.stem for p in SCENARIOS.glob("*.json"))

# run --json field -> sweep column (docs/metrics.md, "Where they appear"), per axis mode.
COLUMNS = {
    "position": {"rms_position_error": "rms_x_error", "max_position_error": "max_x_error"},
    "force": {"rms_force_error": "rms_F_error", "max_force_error": "max_F_error"},
}
COMMON = {"peak_force": "max_abs_F", "overshoot": "overshoot",
          "overshoot_percent": "overshoot_percent", "settling_time": "settling"}


def sweep_row(tmp_path, path):
    sweep = tmp_path / "one.json"
    sweep.write_text(json.dumps({"name": "one", "scenario": str(path)}))
    out = tmp_path / "one-sweep"
    done = cli("sweep", sweep, "-o", out, "-j", "1", "--progress", "none")
    assert done.returncode in (0, 1), done.stderr
    rows = (out / "results.jsonl").read_text().splitlines()
    assert len(rows) == 1
    return json.loads(rows[0])


def test_every_shipped_scenario_is_covered():
    assert len(SHIPPED) >= 10, SHIPPED


@pytest.mark.parametrize("name", SHIPPED)
def test_run_python_and_sweep_give_the_same_metrics(tmp_path, scenario_path, name):
    path = scenario_path(name)
    report = cli_json("run", path, "--json", "--no-trace")
    python = hicsim.run(hicsim.Scenario.load(path)).summary
    assert python["stage_metrics"] == report["stage_metrics"]
    assert python["design_checks"] == report["design_checks"]

    row = sweep_row(tmp_path, path)
    assert row["status"].replace("_", " ") == report["outcome"]["status"]
    last = {}
    for visit in report["stage_metrics"]:
        last[visit["stage"]] = visit
    for stage, visit in last.items():
        assert row[f"{stage}.visits"] == sum(v["stage"] == stage for v in report["stage_metrics"])
        for axis in visit["axes"]:
            fields = {**COMMON, **COLUMNS[axis["mode"]]}
            for field, column in fields.items():
                cell = row[f"{stage}.{column}{axis['axis']}"]
                assert cell == axis[field], (stage, column, axis["axis"])
    checks = report["design_checks"]
    if checks.get("passed") or checks.get("failed"):
        assert row["duality_failed"] == len(checks.get("warnings", []))


def test_strict_refuses_in_python_as_in_the_cli(scenario_path):
    path = scenario_path("nondual_capacitive_position")
    assert cli("run", path, "--strict", "--no-trace").returncode == 1
    with pytest.raises(hicsim.DesignCheckError) as refused:
        hicsim.run(hicsim.Scenario.load(path), strict=True)
    assert refused.value.reasons and refused.value.reasons[0].startswith("stage '")
    # Without strict the failures are warnings and the run goes on.
    assert hicsim.run(hicsim.Scenario.load(path)).summary["design_checks"]["ok"] is False


# Fig. 5's velocity step against the closed form, continuous, by scipy. The loop's
# v/vm = (M s^2 + B s + K) / ((M + Me) s^2 + (B + Be) s + K) (docs/paper-errata.md) has its
# M s^2 from the feed-forward dv_m/dt, which for a step is an impulse no sample sees: the step's
# response is that of (B s + K) / ((M + Me) s^2 + (B + Be) s + K). The sampled loop (1 kHz) is
# within 1 percentage point of its overshoot and 20 ms of its 2 % settling time.
@pytest.mark.parametrize("B", [10.0, 30.0, 100.0])
def test_fig5_velocity_overshoot_and_settling_match_the_closed_form(scenario_path, B):
    np = pytest.importorskip("numpy")
    signal = pytest.importorskip("scipy.signal")
    M, Me, Be, K, v_step, t_step = 1.0, 2.0, 5.0, 300.0, 0.1, 0.2
    s = hicsim.Scenario.load(scenario_path("fig5_resistive_position")).with_params(B=B)
    axis = hicsim.run(s).summary["stage_metrics"][0]["axes"][0]
    assert axis["step_quantity"] == "v"
    assert axis["step_time"] == pytest.approx(t_step, abs=1e-9)
    assert axis["step"] == pytest.approx(v_step, rel=1e-9)
    t = np.linspace(0.0, 3.0 - t_step, 280001)
    _, y = signal.step(signal.lti([B, K], [M + Me, B + Be, K]), T=t)
    overshoot = 100.0 * max(0.0, y.max() - 1.0)
    outside = np.nonzero(np.abs(y - 1.0) > 0.02)[0]
    settling = t[outside[-1]] if len(outside) else 0.0
    assert axis["overshoot_percent"] == pytest.approx(overshoot, abs=1.0)
    assert axis["settling_time"] == pytest.approx(settling, abs=0.02)
