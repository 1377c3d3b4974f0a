# hicsim.diff: `hic-sim diff --json` over files, run results, dicts of arrays and DataFrames.
import numpy as np
import pytest

import hicsim
from conftest import SOURCE_DIR, cli, cli_json

GOLDEN = SOURCE_DIR / "tests" / "golden"


def test_files_equal_the_cli(tmp_path, scenario_path):
    every = (GOLDEN / "EVERY").read_text().strip()  # how the golden traces were written
    actual = tmp_path / "fig5.csv"
    cli("run", scenario_path("fig5_resistive_position"), "--every", every, "-o", actual)
    expected = GOLDEN / "fig5_resistive_position.csv"
    got = hicsim.diff(expected, actual, rtol=1e-5, atol=1e-6)  # docs/golden-traces.md
    assert got == cli_json("diff", expected, actual, "--rtol", "1e-5", "--atol", "1e-6", "--json")
    assert got["same"] is True
    # A different grid is a difference the report names, in both.
    other = tmp_path / "every1.csv"
    cli("run", scenario_path("fig5_resistive_position"), "-o", other)
    got = hicsim.diff(expected, other)
    assert got == cli_json("diff", expected, other, "--json")
    assert got["same"] is False


def test_a_run_against_its_cli_trace_is_the_same(tmp_path, scenario_path):
    path = scenario_path("fig5_resistive_position")
    out = tmp_path / "cli.csv"
    cli("run", path, "-o", out)
    r = hicsim.run(hicsim.Scenario.load(path))
    report = hicsim.diff(out, r, atol=0, rtol=0)  # bit-identical
    assert report["same"], report
    assert report["actual"]["rows"] == len(r)


def test_arrays_and_frames(scenario_path):
    r = hicsim.run(hicsim.Scenario.load(scenario_path("fig5_resistive_position")))
    changed = dict(r.trace)
    changed["F1"] = r.trace["F1"] + 1e-3 * np.ptp(r.trace["F1"])
    report = hicsim.diff(r.trace, changed)
    assert report["same"] is False
    failing = [c["name"] for c in report["columns"] if not c["passed"]]
    assert failing == ["F1"]
    # A wider tube for F1 accepts the change; ignoring it too.
    assert hicsim.diff(r.trace, changed, tolerances={"F1": {"rtol": 1e-2}})["same"]
    assert hicsim.diff(r.trace, changed, ignore=["F1"])["same"]
    assert hicsim.diff(r.to_pandas(), r.to_structured())["same"]


def test_bad_arrays_raise_input_error():
    with pytest.raises(hicsim.InputError):
        hicsim.diff({"t": np.arange(3.0), "x": np.arange(2.0)}, {"t": np.arange(3.0)})
