# hicsim.run: the same numbers as `hic-sim run` on the same scenario, the same summary as
# `run --json`, and runs in parallel threads equal to serial runs.
import threading
import time

import numpy as np
import pytest

import hicsim
from conftest import cli, cli_json, read_csv_columns

# Fields of the summary that depend on the machine or on where a trace went.
VOLATILE = ("wall_time", "real_time_factor", "trace")


def stable(summary):
    return {k: v for k, v in summary.items() if k not in VOLATILE}


def cli_run(tmp_path, path, *args):
    out = tmp_path / "cli.csv"
    report = cli_json("run", path, "-o", out, "--json", *args)
    return read_csv_columns(out), report


def assert_same_trace(trace, columns):
    assert list(trace) == list(columns)
    for name, values in columns.items():
        if name == "stage":
            assert trace[name].tolist() == values.tolist()
        else:
            # Bit-identical: the same engine wrote both, and the CSV holds shortest round-trip
            # decimals.
            np.testing.assert_array_equal(trace[name], values, err_msg=name)


@pytest.mark.parametrize("name", ["fig5_resistive_position", "fig6_capacitive_notch",
                                  "vsmfc_free_space"])
def test_run_matches_the_cli_trace(tmp_path, scenario_path, name):
    r = hicsim.run(hicsim.Scenario.load(scenario_path(name)))
    columns, report = cli_run(tmp_path, scenario_path(name))
    assert_same_trace(r.trace, columns)
    assert stable(r.summary) == stable(report)
    assert r.summary["trace"] == {"path": "", "complete": True}


def test_params_and_every_match_the_cli(tmp_path, scenario_path):
    s = hicsim.Scenario.load(scenario_path("peg_in_hole")).with_params(Bf=300, F_press=12)
    r = hicsim.run(s, every=7)
    columns, report = cli_run(tmp_path, scenario_path("peg_in_hole"), "--every", 7,
                              "--param", "Bf=300", "--param", "F_press=12")
    assert_same_trace(r.trace, columns)
    assert stable(r.summary) == stable(report)
    assert r.outcome == report["outcome"]["status"]
    assert str(r.outcome) == report["outcome"]["status"]
    assert r.stages == report["stages"]


def test_result_views(scenario_path):
    s = hicsim.Scenario.load(scenario_path("fig5_resistive_position"))
    r = hicsim.run(s)
    assert r.columns == s.trace_columns()
    assert len(r) == len(r.trace["t"]) > 1
    assert r.ok and r.outcome.ok
    frame = r.to_pandas()
    assert list(frame.columns) == r.columns
    np.testing.assert_array_equal(frame["x1"].to_numpy(), r.trace["x1"])
    table = r.to_structured()
    np.testing.assert_array_equal(table["t"], r.trace["t"])
    assert table["stage"].tolist() == r.trace["stage"].tolist()


def test_a_failed_run_is_an_outcome(tmp_path, scenario_path):
    # A stage timeout far shorter than the stage: the run stops there, as in the CLI.
    s = hicsim.Scenario.load(scenario_path("fig5_resistive_position"))
    d = s.to_dict()
    d["stages"][0]["timeout"] = 0.01
    d["stages"][0]["transitions"] = [{"when": "t > 100"}]
    r = hicsim.run(hicsim.Scenario.from_dict(d))
    assert not r.ok
    assert r.outcome.status == "stage timed out"
    assert r.outcome.time == pytest.approx(0.01, abs=2 / s.sample_rate)
    assert r.trace["t"][-1] == pytest.approx(r.outcome.time)


def run_variants(scenario, values, parallel):
    results = [None] * len(values)

    def one(k):
        results[k] = hicsim.run(scenario.with_params(Bf=values[k]), every=5)

    if parallel:
        threads = [threading.Thread(target=one, args=(k,)) for k in range(len(values))]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
    else:
        for k in range(len(values)):
            one(k)
    return results


def test_threads_give_the_serial_results(scenario_path):
    s = hicsim.Scenario.load(scenario_path("peg_in_hole"))
    values = [250.0, 300.0]
    serial = run_variants(s, values, parallel=False)
    parallel = run_variants(s, values, parallel=True)
    assert not np.array_equal(serial[0].trace["F1"], serial[1].trace["F1"])  # really two variants
    for a, b in zip(serial, parallel):
        assert list(a.trace) == list(b.trace)
        for name in a.trace:
            np.testing.assert_array_equal(a.trace[name], b.trace[name], err_msg=name)
        assert stable(a.summary) == stable(b.summary)


def test_the_gil_is_released_while_running(scenario_path):
    # While a run holds the GIL no other Python thread executes; this one counts 1 ms sleeps.
    # Fig. 6 stretched to 300 s: long enough (a few tenths of a second at exact-ZOH speed)
    # for the counter to tick many times.
    d = hicsim.Scenario.load(scenario_path("fig6_capacitive_notch")).to_dict()
    d["duration"] = 300.0
    s = hicsim.Scenario.from_dict(d)
    done = threading.Event()
    ticks = []

    def count():
        while not done.is_set():
            time.sleep(0.001)
            ticks.append(1)

    counter = threading.Thread(target=count)
    counter.start()
    time.sleep(0.01)
    before = len(ticks)
    start = time.perf_counter()
    hicsim.run(s, every=100)
    elapsed = time.perf_counter() - start
    during = len(ticks) - before
    done.set()
    counter.join()
    assert elapsed > 0.05, "the run is too short to tell"
    # The counter needs >= ~1 ms per tick, so it can tick at most elapsed/1 ms times; with the
    # GIL held it could tick at most once or twice (when the run starts and ends).
    assert during >= 5, f"{during} ticks during a {elapsed:.3f} s run"
