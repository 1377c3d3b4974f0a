# hicsim.analyze: the report of `hic-sim analyze --json` and the curves of `analyze --csv`.
import csv

import numpy as np

import hicsim
from conftest import cli, cli_json


def test_report_equals_the_cli(scenario_path):
    path = scenario_path("fig6_capacitive_notch")
    report = hicsim.analyze(hicsim.Scenario.load(path))
    report.pop("frequency_response")
    assert report == cli_json("analyze", path, "--json")


def test_frequency_responses_equal_the_cli_csv(tmp_path, scenario_path):
    path = scenario_path("fig5_resistive_position")
    out = tmp_path / "bode.csv"
    cli("analyze", path, "--csv", out, "--from", 1, "--to", 1000, "--points", 50, "--no-edges")
    with open(out, newline="") as f:
        rows = list(csv.reader(f))
    header, data = rows[0], np.array([[float(v) for v in r] for r in rows[1:]])
    table = {name: data[:, k] for k, name in enumerate(header)}

    report = hicsim.analyze(hicsim.Scenario.load(path), start=1, stop=1000, points=50,
                            edges=False)
    fr = report["frequency_response"]
    np.testing.assert_array_equal(fr["omega"], table["omega"])
    assert set(fr["curves"]) == {name[:-3] for name in header if name.endswith(".dB")}
    for name, h in fr["curves"].items():
        assert h.dtype == np.complex128 and h.shape == fr["omega"].shape
        finite = np.isfinite(h)
        db = 20 * np.log10(np.abs(h[finite]))
        # The CSV's dB values are clamped at -400 dB and printed to limited precision.
        np.testing.assert_allclose(np.maximum(db, -400), table[name + ".dB"][finite],
                                   rtol=1e-6, atol=1e-6, err_msg=name)
        assert np.all(np.isnan(table[name + ".dB"][~finite]))
    # The closed loop v/v_m of Fig. 5 tends to 1 at low frequency (its DC gain).
    move = [k for k in fr["curves"] if k.endswith("v/v_m")][0]
    assert abs(fr["curves"][move][0] - 1) < 0.05


def test_custom_grid(scenario_path):
    report = hicsim.analyze(hicsim.Scenario.load(scenario_path("fig5_resistive_position")),
                            omega=[1.0, 10.0, 100.0], edges=False, sampled=False)
    fr = report["frequency_response"]
    assert fr["omega"].tolist() == [1.0, 10.0, 100.0]
    assert not any(k.endswith(".sampled") for k in fr["curves"])
