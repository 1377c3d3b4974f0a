# hicsim.design (python/src/py_design.cpp, docs/python.md): the study of `hic-sim design`, its
# report the CLI's --json (bit for bit, but for the grid's wall time and the files written), the chart's arrays
# consistent with the report, the same for any number of threads, a dict in, located errors, the
# chosen design's scenario that runs, and Ctrl-C.
import json
import os
import signal
import threading
import time

import numpy as np
import pytest

import hicsim
from conftest import SCENARIOS, cli

POSITION = SCENARIOS / "designs" / "position_resistive_range.json"
THREE = SCENARIOS / "designs" / "position_resistive_mass_damping_stiffness.json"


def without_wall_time(report):
    """The report but for the grid's wall time and the CLI's list of the files it wrote."""
    report = json.loads(json.dumps(report))
    del report["grid"]["seconds"]
    report["search"].pop("seconds", None)
    report.pop("outputs", None)
    return report


@pytest.fixture(scope="module")
def position():
    return hicsim.design(POSITION, jobs=2)


def test_the_report_is_the_clis(position, tmp_path):
    done = cli("design", POSITION, "--json", "--no-chart", "-o", tmp_path / "out", "-j", "2")
    assert done.returncode == 0, done.stderr
    assert without_wall_time(position.report) == without_wall_time(json.loads(done.stdout))


def test_the_arrays_are_the_grid_of_the_report(position):
    nx, ny = len(position.x), len(position.y)
    assert (position.x_name, position.y_name) == ("B", "K")
    assert position.feasible.shape == position.objective.shape == (ny, nx)
    assert position.worst_radius.shape == position.passivity_margin.shape == (ny, nx)
    assert int(position.feasible.sum()) == position.report["grid"]["feasible"]
    assert nx * ny == position.report["grid"]["candidates"]
    # The design file's grid: B linear on [2, 400], K logarithmic on [10, 20000], 60 each.
    np.testing.assert_allclose(position.x, np.linspace(2, 400, 60), rtol=1e-15)
    np.testing.assert_allclose(position.y, np.geomspace(10, 20000, 60), rtol=1e-13)
    best = position.best
    i = int(np.flatnonzero(position.x == best["B"])[0])
    j = int(np.flatnonzero(position.y == best["K"])[0])
    assert position.feasible[j, i]
    assert position.objective[j, i] == best["objective"]
    # The best is the smallest worst-case settling time over the feasible cells.
    assert best["objective"] == position.objective[position.feasible].min()


def test_the_result_does_not_depend_on_the_thread_count(position):
    one = hicsim.design(POSITION, jobs=1, verify=False)
    for name in ("feasible", "objective", "worst_radius", "passivity_margin"):
        np.testing.assert_array_equal(getattr(one, name), getattr(position, name))
    assert one.best == position.best


def test_the_chosen_design_runs(position):
    assert position.ok
    run = hicsim.run(position.scenario)
    assert run.ok
    # The scenario holds the chosen B and K.
    params = position.scenario.to_dict()["parameters"]
    assert (params["B"], params["K"]) == (position.best["B"], position.best["K"])


def test_a_dict_and_its_errors(position):
    document = json.loads(POSITION.read_text())
    document["scenario"] = str(SCENARIOS / "fig5_resistive_position.json")
    document["free"][0]["linspace"] = [2, 400, 7]
    small = hicsim.design(document, verify=False)
    assert small.feasible.shape == (60, 7)
    document["free"][0]["linspace"] = [400, 2, 7]
    with pytest.raises(hicsim.InputError, match="/free/0"):
        hicsim.design(document)
    with pytest.raises(ValueError):
        hicsim.design(POSITION, jobs=0)


def long_grid():
    document = json.loads(POSITION.read_text())
    document["free"][0]["linspace"] = [2, 400, 2000]  # ~2 min of grid: only the signal ends it
    return document


def long_optimization():
    document = json.loads(THREE.read_text())
    document["search"] = {"method": "optimize", "evaluations": 100000, "tolerance": 1e-12}
    return document


@pytest.mark.parametrize("make", [long_grid, long_optimization], ids=["grid", "optimizer"])
def test_ctrl_c_stops_the_search(make):
    document = make()
    document["scenario"] = str(SCENARIOS / "fig5_resistive_position.json")
    sent = []

    def send():
        sent.append(time.perf_counter())
        os.kill(os.getpid(), signal.SIGINT)

    timer = threading.Timer(0.3, send)
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt) as caught:
            hicsim.design(document, jobs=2)
        latency = time.perf_counter() - sent[0]
    finally:
        timer.cancel()
        timer.join()
    assert caught.value.partial_result is None
    assert latency < 0.5, f"KeyboardInterrupt {latency:.3f} s after the signal"


def test_three_free_parameters(tmp_path):
    result = hicsim.design(THREE, jobs=2, verify=False)
    done = cli("design", THREE, "--json", "--no-chart", "--no-verify", "-o", tmp_path / "out")
    assert done.returncode == 0, done.stderr
    assert without_wall_time(result.report) == without_wall_time(json.loads(done.stdout))
    assert result.free == ["B", "K", "M"]
    assert result.report["search"]["method"] == "optimize"
    assert (result.x_name, result.y_name) == ("B", "K")
    # The chart is the (B, K) plane through the chosen M (the optimiser's, unless a cell of
    # that plane is better still).
    assert list(result.through) == ["M"]
    if result.report["search"]["found_by"] == "optimizer":
        assert result.through["M"] == result.best["M"]
    params = result.scenario.to_dict()["parameters"]
    assert [params[n] for n in result.free] == [result.best[n] for n in result.free]
    assert hicsim.run(result.scenario).ok
