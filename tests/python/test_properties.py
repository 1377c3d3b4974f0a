# Property-based test of hicsim's public API (Hypothesis, Debian python3-hypothesis): random
# types and values for every argument of every entry point. No input may crash the process;
# every failure is a Python exception with a message. Paths with an embedded NUL are refused
# (docs/reliability.md, class 7), and concurrent runs of one Scenario agree.
import math
import threading

import pytest

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import given, settings, strategies as st  # noqa: E402

import hicsim  # noqa: E402
from conftest import SCENARIOS  # noqa: E402

FIG5 = str(SCENARIOS / "fig5_resistive_position.json")

scalars = st.one_of(st.none(), st.booleans(), st.integers(min_value=-2**70, max_value=2**70),
                    st.floats(allow_nan=True, allow_infinity=True), st.text(max_size=30),
                    st.binary(max_size=10))
values = st.recursive(scalars, lambda inner: st.one_of(st.lists(inner, max_size=4),
                                                      st.dictionaries(st.text(max_size=8), inner,
                                                                      max_size=4)),
                      max_leaves=12)
# database=None: no .hypothesis/ folder in the source tree (CTest runs from there).
SETTINGS = settings(max_examples=40, deadline=None, database=None)


def call(function, *args, **kwargs):
    """Calls; a failure must be an Exception with a message (a crash ends the test run)."""
    try:
        return function(*args, **kwargs)
    except Exception as error:  # noqa: BLE001 - the property: any exception, with a message
        assert str(error), f"{type(error).__name__} without a message"
        return None


@SETTINGS
@given(values, values)
def test_scenario_constructors_take_any_value(document, params):
    call(hicsim.Scenario.from_dict, document, "p.json", params)
    call(hicsim.Scenario.from_json, document, "p.json", params)
    call(hicsim.Scenario.load, document, params)


@SETTINGS
@given(st.text(max_size=40), values)
def test_from_json_takes_any_text(text, params):
    call(hicsim.Scenario.from_json, text)
    call(hicsim.Scenario.from_json, text, "x.json", params)


@SETTINGS
@given(st.text(max_size=20), st.text(max_size=20))
def test_a_path_with_a_nul_is_refused(before, after):
    for function in (hicsim.Scenario.load, hicsim.read_trace):
        with pytest.raises(Exception) as caught:
            function(FIG5 + "\0" + before + after)
        assert str(caught.value)


@SETTINGS
@given(values, values, values)
def test_scenario_methods_take_any_value(params, every, omega):
    s = hicsim.Scenario.load(FIG5)
    call(s.with_params, params)
    call(hicsim.check_duality, s)
    call(hicsim.check_duality, env=params, manipulator=every, mode=omega)
    call(hicsim.analyze, s, omega)
    if not isinstance(every, int) or every < 1:  # (a valid `every` is a whole run: slow)
        call(hicsim.run, s, every=every)


@settings(max_examples=20, deadline=None, database=None)
@given(st.floats(allow_nan=True, allow_infinity=True), st.floats(allow_nan=True, allow_infinity=True))
def test_any_float_parameter_is_a_result_or_an_input_error(K, B):
    try:
        s = hicsim.Scenario.load(FIG5).with_params(K=K, B=B)
    except hicsim.InputError as error:
        assert str(error)
        return
    assert math.isfinite(K) and math.isfinite(B)
    summary = call(hicsim.check_duality, s)
    assert summary is None or isinstance(summary, dict)


def test_concurrent_runs_of_one_scenario_agree():
    s = hicsim.Scenario.load(FIG5)
    results = [None] * 4

    def work(k):
        results[k] = hicsim.run(s).summary

    threads = [threading.Thread(target=work, args=(k,)) for k in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    stable = [{k: v for k, v in r.items() if k not in ("wall_time", "real_time_factor", "trace")}
              for r in results]
    assert all(r == stable[0] for r in stable)
