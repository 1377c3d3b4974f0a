# Python types at the module's edges: paths as os.PathLike, numpy numbers, expression
# overrides, TypeErrors with a message (never a pybind11 cast error), pickling and copying
# (also across processes), and to_dict documents that load from any working directory.
import copy
import json
import os
import pathlib
import pickle
from concurrent.futures import ProcessPoolExecutor

import numpy as np
import pytest

import hicsim
from conftest import SOURCE_DIR

PYBIND_WORDS = ("incompatible function arguments", "Unable to cast", "pybind11")


def no_pybind_words(error):
    assert not any(w in str(error) for w in PYBIND_WORDS), str(error)


def test_paths_may_be_pathlike(scenario_path):
    path = pathlib.Path(scenario_path("fig5_resistive_position"))
    assert hicsim.Scenario.load(path).name == hicsim.Scenario.load(str(path)).name
    assert hicsim.Scenario.load(os.fsencode(path)).file == str(path)
    with pytest.raises(TypeError) as caught:
        hicsim.Scenario.load(42)
    no_pybind_words(caught.value)


def test_numpy_numbers_in_documents_and_overrides(scenario_path):
    path = scenario_path("peg_in_hole")
    document = json.loads(pathlib.Path(path).read_text())
    plain = hicsim.Scenario.from_dict(document, label=path)
    document["parameters"]["Kp"] = np.int64(document["parameters"]["Kp"])
    document["duration"] = np.float64(document["duration"])
    s = hicsim.Scenario.from_dict(document, label=path)
    assert s.parameters == plain.parameters and s.duration == plain.duration
    assert plain.with_params(Kp=np.int64(900)).parameters["Kp"] == 900
    assert plain.with_params({"Kp": np.float32(900.0)}).parameters["Kp"] == 900
    assert plain.with_params(Kp=np.array(900.0)).parameters["Kp"] == 900
    for bad in ([1, 2], np.array([1.0, 2.0]), None, object()):
        with pytest.raises(TypeError, match="parameter 'Kp': expected a number") as caught:
            plain.with_params(Kp=bad)
        no_pybind_words(caught.value)
    with pytest.raises(hicsim.InputError, match="not finite"):
        plain.with_params(Kp=np.inf)
    with pytest.raises(TypeError, match="no JSON form") as caught:
        hicsim.Scenario.from_dict({"name": object()})
    no_pybind_words(caught.value)
    with pytest.raises(TypeError, match="expected a dict") as caught:
        hicsim.Scenario.from_dict([1, 2])
    no_pybind_words(caught.value)


def test_expression_overrides_as_the_cli_evaluates_them(scenario_path):
    s = hicsim.Scenario.load(scenario_path("peg_in_hole"))
    p = s.parameters
    t = s.with_params(Kp="2*Kp", Bp="Kp/10")  # own name: the value replaced
    assert t.parameters["Kp"] == 2 * p["Kp"]
    assert t.parameters["Bp"] == 2 * p["Kp"] / 10  # reads the new Kp, as --param does
    assert s.with_params(Kp="900").parameters["Kp"] == 900
    with pytest.raises(hicsim.InputError, match=r"Kp='2\*\*'") as caught:
        s.with_params(Kp="2**")
    assert caught.value.column is not None
    with pytest.raises(hicsim.InputError, match="Kpp"):
        s.with_params(Kpp="2*Kp")
    with pytest.raises(hicsim.InputError, match="cycle"):
        s.with_params(Kp="Bp", Bp="Kp")


def test_pickle_and_copy_keep_everything(scenario_path):
    s = hicsim.Scenario.load(scenario_path("peg_in_hole")).with_params(Bf=300)
    for t in (pickle.loads(pickle.dumps(s)), copy.copy(s), copy.deepcopy(s)):
        assert t.parameters == s.parameters and t.overrides == s.overrides
        assert t.to_dict() == s.to_dict() and t.file == s.file
    r = hicsim.run(hicsim.Scenario.load(scenario_path("fig5_resistive_position")))
    for q in (pickle.loads(pickle.dumps(r)), copy.deepcopy(r)):
        assert q.summary == r.summary and q.outcome == r.outcome
        for name in r.trace:
            np.testing.assert_array_equal(q.trace[name], r.trace[name])
    report = hicsim.analyze(r.scenario, points=20)
    assert pickle.loads(pickle.dumps(report))["ok"] == report["ok"]
    duality = hicsim.check_duality(r.scenario)
    copied = copy.deepcopy(duality)
    assert type(copied) is hicsim.DualityReport
    assert hicsim.reports.to_json_ready(copied) == hicsim.reports.to_json_ready(duality)


def _run_in_a_process(s):
    r = hicsim.run(s)
    return r


def test_runs_in_a_process_pool_equal_runs_here(scenario_path):
    s = hicsim.Scenario.load(scenario_path("fig5_resistive_position"))
    variants = [s.with_params(K=k) for k in (200.0, 400.0)]
    with ProcessPoolExecutor(2) as pool:
        remote = list(pool.map(_run_in_a_process, variants))
    for v, r in zip(variants, remote):
        here = hicsim.run(v)
        assert r.summary["outcome"] == here.summary["outcome"]
        for name in here.trace:
            np.testing.assert_array_equal(r.trace[name], here.trace[name])


def test_to_dict_of_a_urdf_scenario_loads_from_anywhere(tmp_path, monkeypatch):
    monkeypatch.chdir(SOURCE_DIR)
    s = hicsim.Scenario.load(pathlib.Path("scenarios/peg_in_hole_urdf.json"))  # relative
    d = s.to_dict()
    assert os.path.isabs(d["plant"]["urdf"])
    monkeypatch.chdir(tmp_path)  # the relative URDF path would be wrong here
    t = hicsim.Scenario.from_dict(d)
    assert t.parameters == s.parameters
    short = t.to_dict()
    short["duration"] = 0.05
    here = hicsim.run(hicsim.Scenario.from_dict(short))
    monkeypatch.chdir(SOURCE_DIR)  # the same document with the file's relative path
    short["plant"]["urdf"] = "../models/rp_arm.urdf"
    there = hicsim.run(hicsim.Scenario.from_dict(short, label="scenarios/peg_in_hole_urdf.json"))
    assert here.summary["outcome"] == there.summary["outcome"] and len(here) == len(there) > 10
    for name in here.trace:
        if name != "stage":
            np.testing.assert_array_equal(here.trace[name], there.trace[name], err_msg=name)
    monkeypatch.chdir(tmp_path)
    assert pickle.loads(pickle.dumps(s)).to_dict() == d
    assert s.with_params(Bf=300).parameters["Bf"] == 300  # relative label, other cwd
