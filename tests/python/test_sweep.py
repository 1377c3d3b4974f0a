# hicsim.sweep: the CLI's results.csv as a DataFrame (same columns, the same doubles), progress,
# Ctrl-C with the finished rows kept and resumed; the grids equal numpy's.
import csv
import json
import os
import signal
import subprocess
import sys
import threading
import time

import numpy as np
import pandas
import pytest

import hicsim
from conftest import SCENARIOS, SOURCE_DIR, cli

VOLATILE = ("wall_time",)  # the one machine-dependent column


def small_sweep(**grid):
    return {"name": "py_small", "scenario": str(SCENARIOS / "fig5_resistive_position.json"),
            "grid": {"parameters": grid or {"B": {"linspace": [20, 60, 3]},
                                            "K": {"logspace": [200, 600, 2]}}}}


def assert_same_table(frame, reference):
    assert list(frame.columns) == list(reference.columns)
    assert len(frame) == len(reference)
    for name in frame.columns:
        if any(name.endswith(v) for v in VOLATILE):
            continue
        a, b = frame[name].to_numpy(), reference[name].to_numpy()
        if a.dtype.kind == "f":
            np.testing.assert_array_equal(a, b, err_msg=name)  # NaN equals NaN here
        else:
            assert a.tolist() == b.tolist(), name


def test_the_frame_is_the_clis_results_csv(tmp_path):
    path = tmp_path / "small.json"
    path.write_text(json.dumps(small_sweep()))
    cli("sweep", path, "-o", tmp_path / "cli", "-j", 2)
    text = tmp_path / "cli" / "results.csv"
    frame = hicsim.sweep(path, jobs=2, progress=False)
    assert_same_table(frame, pandas.read_csv(text, float_precision="round_trip"))
    # Every number is the very double the CLI wrote (its shortest round-trip decimals).
    with open(text, newline="") as f:
        rows = list(csv.DictReader(f))
    for name in frame.columns:
        if frame[name].dtype.kind == "f" and not any(name.endswith(v) for v in VOLATILE):
            expect = [float(r[name]) if r[name] != "" else np.nan for r in rows]
            np.testing.assert_array_equal(frame[name].to_numpy(), expect, err_msg=name)
    # A dict gives the same, and so does a Path.
    assert_same_table(hicsim.sweep(small_sweep(), progress=False), frame)


def test_progress_reaches_the_total(capsys):
    calls = []
    frame = hicsim.sweep(small_sweep(), jobs=1, progress=lambda *a: calls.append(a))
    assert calls[-1] == (len(frame), 0, len(frame))
    assert [c[0] for c in calls] == sorted(c[0] for c in calls)
    hicsim.sweep(small_sweep(), jobs=1, progress=True)  # tqdm when installed
    assert "6/6" in capsys.readouterr().err


def test_ctrl_c_stops_a_sweep_and_out_resumes_it(tmp_path):
    spec = json.loads((SOURCE_DIR / "bench" / "sweep" / "fig5_1k.json").read_text())
    # Fig. 5 ten times longer (30 s): 1000 variants then take seconds, not the fraction of a
    # second a quiet machine needs for the 3 s scenario, so the signal comes mid-sweep.
    scenario = json.loads((SCENARIOS / "fig5_resistive_position.json").read_text())
    scenario["duration"] = 30.0
    (tmp_path / "fig5_long.json").write_text(json.dumps(scenario))
    spec["scenario"] = str(tmp_path / "fig5_long.json")
    out = tmp_path / "out"
    sent = []

    def send():
        sent.append(time.perf_counter())
        os.kill(os.getpid(), signal.SIGINT)

    threading.Timer(0.3, send).start()
    with pytest.raises(KeyboardInterrupt) as caught:
        hicsim.sweep(spec, jobs=2, progress=False, out=out)
    latency = time.perf_counter() - sent[0]
    print(f"sweep: signal to KeyboardInterrupt {latency * 1e3:.1f} ms")
    # 0.1 s is the aim (docs/python.md gives measurements); the margin is for a loaded
    # 2-core CI machine, where the workers wait for a core to see the stop.
    assert latency < 0.5
    partial = caught.value.partial_result
    assert 0 < len(partial) < 1000
    assert (partial["status"] == "completed").all()  # interrupted variants are left out
    assert len(pandas.read_csv(out / "results.csv")) == len(partial)
    done = hicsim.sweep(spec, jobs=2, progress=False, out=out)  # continues
    assert len(done) == 1000 and done["index"].tolist() == list(range(1000))
    rows = done.set_index("index").loc[partial["index"]].reset_index()
    assert_same_table(rows, partial)
    again = json.loads(json.dumps(spec))
    again["grid"]["parameters"]["B"]["linspace"][2] = 11
    with pytest.raises(hicsim.InputError, match="another sweep"):
        hicsim.sweep(again, progress=False, out=out)


def numpy_without_avx512(expression):
    """`expression` evaluated by numpy with its AVX-512 (SVML) loops disabled: the C library's
    log10 and pow, as the sweep uses."""
    env = dict(os.environ, NPY_DISABLE_CPU_FEATURES="AVX512_SKX AVX512_CLX AVX512_CNL AVX512_ICL")
    code = f"import numpy as np, sys; sys.stdout.write(repr(({expression}).tolist()))"
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env,
                          check=True)
    return np.array(eval(done.stdout))


@pytest.mark.parametrize("low,high,n", [(0.1, 7.3, 1000), (20, 60, 10), (-3.5, 1e4, 777),
                                         (5, 5, 4), (1e-300, 1e-299, 50)])
def test_linspace_is_numpys_bit_for_bit(low, high, n):
    grid = hicsim.sweep_grid(small_sweep(B={"linspace": [low, high, n]}))["B"]
    np.testing.assert_array_equal(grid, np.linspace(low, high, n))


@pytest.mark.parametrize("low,high,n", [(1e-3, 5e4, 1000), (200, 600, 100), (5000, 50000, 4)])
def test_logspace_is_numpys_geomspace_bit_for_bit(low, high, n):
    grid = hicsim.sweep_grid(small_sweep(B={"logspace": [low, high, n]}))["B"]
    np.testing.assert_array_equal(grid, numpy_without_avx512(f"np.geomspace({low}, {high}, {n})"))
    # numpy's own AVX-512 loops (where the CPU has them) are a few ulp away.
    np.testing.assert_allclose(grid, np.geomspace(low, high, n), rtol=8 * 2.0**-52, atol=0)
