# hicsim.analyze: the report of `hic-sim analyze --json` and the curves of `analyze --csv`.
import csv

import numpy as np
import pytest

import hicsim
from conftest import cli, cli_json


def test_report_equals_the_cli(scenario_path):
    path = scenario_path("fig6_capacitive_notch")
    report = hicsim.analyze(hicsim.Scenario.load(path))
    assert isinstance(report, hicsim.AnalysisReport) and isinstance(report, dict)
    report.pop("frequency_response")
    for axis in report["axes"]:
        for t in axis["transfer_functions"]:
            t.pop("discrete")  # Python's addition (below)
    # complex arrays back to the JSON's [re, im] pairs: the very numbers
    assert hicsim.reports.to_json_ready(report) == cli_json("analyze", path, "--json")


def test_poles_zeros_and_eigenvalues_are_complex_arrays(scenario_path):
    path = scenario_path("fig5_resistive_position")
    report = hicsim.analyze(hicsim.Scenario.load(path))
    cli_report = cli_json("analyze", path, "--json")
    for axis, cli_axis in zip(report.axes, cli_report["axes"]):
        for t, cli_t in zip(axis["transfer_functions"], cli_axis["transfer_functions"]):
            for key in ("poles", "zeros"):
                assert t[key].dtype == np.complex128
                np.testing.assert_array_equal(t[key].real, [p[0] for p in cli_t[key]])
                np.testing.assert_array_equal(t[key].imag, [p[1] for p in cli_t[key]])
            for d in t["dominant_poles"]:
                assert isinstance(d["pole"], complex)
            # the poles are the denominator's roots
            np.testing.assert_allclose(np.sort_complex(t["poles"]),
                                       np.sort_complex(np.roots(t["denominator"])), rtol=1e-9)
        assert axis["sampled_data"]["eigenvalues"].dtype == np.complex128
    duality = hicsim.check_duality(hicsim.Scenario.load(path))
    assert isinstance(duality, hicsim.DualityReport) and duality.ok
    assert duality.checks[0]["poles"].dtype == np.complex128


@pytest.mark.filterwarnings("ignore:Badly conditioned filter coefficients")
def test_discrete_transfer_functions_are_the_zoh_equivalents(scenario_path):
    signal = pytest.importorskip("scipy.signal")
    for name in ("fig5_resistive_position", "fig6_capacitive_notch", "peg_in_hole"):
        report = hicsim.analyze(hicsim.Scenario.load(scenario_path(name)), points=10)
        T = 1.0 / report["sample_rate"]
        assert report.sample_time == T
        checked = 0
        for axis in report.axes:
            for t in axis["transfer_functions"]:
                num, den = np.array(t["numerator"]), np.array(t["denominator"])
                if len(num) > len(den):  # improper: no ZOH equivalent
                    assert t["discrete"] is None
                    continue
                d = t["discrete"]
                assert d["sample_time"] == T and d["method"] == "zoh"
                numd, dend, dt = signal.cont2discrete((num, den), T, method="zoh")
                numd = np.atleast_2d(numd)[0]
                scale = dend[0]
                # scipy realises and exponentiates in its own way: the coefficients agree to
                # 1e-7 of the largest (poles clustered near z = 1 make them sensitive)
                np.testing.assert_allclose(d["denominator"], dend / scale, rtol=0,
                                           atol=1e-7 * abs(dend / scale).max(),
                                           err_msg=f"{name} {t['name']}")
                np.testing.assert_allclose(d["numerator"], numd / scale, rtol=0,
                                           atol=1e-7 * abs(numd / scale).max(),
                                           err_msg=f"{name} {t['name']}")
                # the exact ZOH maps each pole p of H(s) to exp(p T) (to 1e-7: the eigenvalues
                # of a companion-form Ad are sensitive)
                np.testing.assert_allclose(np.sort_complex(d["poles"]),
                                           np.sort_complex(np.exp(t["poles"] * T)), rtol=1e-7,
                                           err_msg=f"{name} {t['name']}")
                # and the same frequency response as scipy's dlti of it, below Nyquist. Loose:
                # poles clustered near z = 1 (T = 1 ms) make the polynomial form lose digits
                # (scipy warns "badly conditioned"); the coefficients above are the strict test.
                w = np.geomspace(0.1, 0.9 * np.pi / T, 30)
                _, ours = signal.dlti(d["numerator"], d["denominator"], dt=T).freqresp(w * T)
                _, theirs = signal.dlti(numd, dend, dt=T).freqresp(w * T)
                np.testing.assert_allclose(ours, theirs, rtol=1e-4, atol=1e-9)
                # ZOH keeps the DC gain of a stable H(s) with a finite one
                if isinstance(t["dc_gain"], float) and np.all(np.abs(d["poles"]) < 1):
                    at_1 = np.polyval(d["denominator"], 1)
                    cancelled = 1e-9 * np.abs(d["numerator"]).sum() / abs(at_1)  # a zero at z = 1
                    assert np.polyval(d["numerator"], 1) / at_1 == \
                        pytest.approx(t["dc_gain"], rel=1e-6, abs=cancelled)
                checked += 1
        assert checked > 0, name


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
