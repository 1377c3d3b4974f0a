# hicsim.check_duality: the fields and values of `hic-sim check-duality --json`, both forms
# (the poles, complex arrays in Python, compared as the JSON's [re, im] pairs: the very numbers).
import pytest

import hicsim
from conftest import SCENARIOS, cli, cli_json
from hicsim.reports import to_json_ready

SHIPPED = sorted(SCENARIOS.glob("*.json"))


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.stem)
def test_scenario_form_equals_the_cli(path):
    assert to_json_ready(hicsim.check_duality(hicsim.Scenario.load(str(path)))) == \
        cli_json("check-duality", path, "--json")


def test_scenario_with_params_equals_the_cli_with_param(scenario_path):
    s = hicsim.Scenario.load(scenario_path("peg_in_hole")).with_params(Bf=300)
    assert to_json_ready(hicsim.check_duality(s)) == \
        cli_json("check-duality", scenario_path("peg_in_hole"), "--param", "Bf=300", "--json")


@pytest.mark.parametrize("env,manipulator,mode,params", [
    ("Be + Ke/s", "M*s + B", "force", {"Be": 20, "Ke": 2000, "M": 1, "B": 50}),  # dual
    # a capacitive environment under position control: not dual
    ("Be + Ke/s", "M*s + B", "position", {"Be": 20, "Ke": 2000, "M": 1, "B": 50}),
    ("Me*s", "M*s + B + K/s", "position", {"Me": 2, "M": 1, "B": 30, "K": 300}),
])
def test_pair_form_equals_the_cli(env, manipulator, mode, params):
    cli_params = [a for name, value in params.items() for a in ("--param", f"{name}={value}")]
    expected = cli_json("check-duality", "--env", env, "--manipulator", manipulator,
                        "--mode", mode, *cli_params, "--json")
    got = hicsim.check_duality(env=env, manipulator=manipulator, mode=mode, params=params)
    assert to_json_ready(got) == expected
    assert isinstance(got["ok"], bool)


def test_pair_form_errors_name_the_argument_and_column():
    with pytest.raises(hicsim.InputError) as caught:
        hicsim.check_duality(env="Be + ", manipulator="M*s", mode="force", params={"Be": 1})
    assert caught.value.file == "env"
    assert caught.value.column is not None
    done = cli("check-duality", "--env", "Be + ", "--manipulator", "M*s", "--mode", "force",
               "--param", "Be=1", check=False)
    assert done.returncode == 2
    assert caught.value.message in done.stderr
    with pytest.raises(hicsim.InputError):
        hicsim.check_duality(env="Be", manipulator="M*s", mode="sideways", params={"Be": 1})


def test_one_form_at_a_time(scenario_path):
    s = hicsim.Scenario.load(scenario_path("fig5_resistive_position"))
    with pytest.raises(TypeError):
        hicsim.check_duality(s, env="Be")
    with pytest.raises(TypeError):
        hicsim.check_duality(env="Be", mode="force")
