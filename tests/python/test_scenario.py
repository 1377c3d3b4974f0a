# hicsim.Scenario: the CLI's strict loader, its messages and JSON pointers; parameters.
import json
import pathlib

import pytest

import hicsim
from conftest import SCENARIOS, SOURCE_DIR, cli

BROKEN = sorted((SOURCE_DIR / "tests" / "scenario" / "broken").glob("*.json"))


def test_load_reads_the_file(scenario_path):
    s = hicsim.Scenario.load(scenario_path("peg_in_hole"))
    document = json.loads(pathlib.Path(scenario_path("peg_in_hole")).read_text())
    assert s.name == document["name"]
    assert s.duration == document["duration"]
    assert s.sample_rate == document["controller"]["sample_rate"]
    assert s.stages == [stage["name"] for stage in document["stages"]]
    assert s.parameters["Kp"] == document["parameters"]["Kp"]
    # An expression parameter is evaluated: Ke = Kt*Kw/(Kt + Kw).
    p = document["parameters"]
    assert s.parameters["Ke"] == pytest.approx(p["Kt"] * p["Kw"] / (p["Kt"] + p["Kw"]), rel=1e-15)


@pytest.mark.parametrize("path", BROKEN, ids=lambda p: p.stem)
def test_refuses_what_the_cli_refuses_with_the_same_place(path):
    expect = json.loads(path.with_suffix(".expect").read_text())
    with pytest.raises(hicsim.InputError) as caught:
        hicsim.Scenario.load(str(path))
    e = caught.value
    assert isinstance(e, ValueError)
    assert e.pointer == expect["pointer"]
    assert expect["message"] in e.message
    assert e.column == expect["column"]
    assert e.file == str(path)
    # The very message `hic-sim validate` prints.
    done = cli("validate", path, check=False)
    assert done.returncode == 2
    assert str(e) in done.stderr


def test_from_dict_refuses_with_pointer(scenario_path):
    document = json.loads(pathlib.Path(scenario_path("fig5_resistive_position")).read_text())
    document["stages"][0]["axes"][0]["mode"] = "sideways"
    with pytest.raises(hicsim.InputError) as caught:
        hicsim.Scenario.from_dict(document)
    assert caught.value.pointer == "/stages/0/axes/0/mode"
    assert caught.value.file == "<dict>"


def test_from_json_syntax_error_names_line_and_column():
    with pytest.raises(hicsim.InputError) as caught:
        hicsim.Scenario.from_json('{"name": "x",\n  "duration": }', label="mine.json")
    assert caught.value.file == "mine.json"
    assert "line 2" in str(caught.value)


def test_with_params_overrides_and_reevaluates(scenario_path):
    s = hicsim.Scenario.load(scenario_path("peg_in_hole"))
    t = s.with_params(Kp=900, Kt=10000.0)
    assert t.parameters["Kp"] == 900
    assert t.parameters["Ke"] == pytest.approx(10000.0 * t.parameters["Kw"] /
                                               (10000.0 + t.parameters["Kw"]), rel=1e-15)
    assert s.parameters["Kp"] != 900  # the original is unchanged
    assert t.with_params({"Bp": 60}).parameters["Kp"] == 900  # overrides accumulate
    assert hicsim.Scenario.load(scenario_path("peg_in_hole"), {"Kp": 900}).parameters == \
        t.with_params(Kt=s.parameters["Kt"]).parameters


def test_with_params_refuses_an_unknown_name(scenario_path):
    s = hicsim.Scenario.load(scenario_path("peg_in_hole"))
    with pytest.raises(hicsim.InputError) as caught:
        s.with_params(Kpp=1.0)
    assert "Kpp" in str(caught.value)
    done = cli("validate", scenario_path("peg_in_hole"), check=False)
    assert done.returncode == 0


def test_to_dict_round_trips_with_overrides(scenario_path):
    s = hicsim.Scenario.load(scenario_path("peg_in_hole")).with_params(Bf=300)
    d = s.to_dict()
    assert d["parameters"]["Bf"] == 300
    again = hicsim.Scenario.from_dict(d)
    assert again.parameters == s.parameters
    assert again.name == s.name


def test_every_shipped_scenario_loads():
    for path in sorted(SCENARIOS.glob("*.json")):
        s = hicsim.Scenario.load(str(path))
        assert s.trace_columns()[:2] == ["t", "stage"]
