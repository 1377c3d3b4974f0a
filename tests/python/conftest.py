# Shared by the hicsim tests: where the CLI and the sources are (CTest sets HIC_SIM and
# HIC_SIM_SOURCE_DIR, tests/python/CMakeLists.txt), and running the CLI.
import csv
import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("HIC_SIM_SOURCE_DIR",
                                         pathlib.Path(__file__).resolve().parents[2]))
SCENARIOS = SOURCE_DIR / "scenarios"
HIC_SIM = os.environ.get("HIC_SIM", str(SOURCE_DIR / "build" / "src" / "cli" / "hic-sim"))


def cli(*args, check=True):
    """Runs hic-sim; returns the CompletedProcess (text)."""
    done = subprocess.run([HIC_SIM, *map(str, args)], capture_output=True, text=True)
    if check and done.returncode not in (0, 1):
        raise AssertionError(f"hic-sim {' '.join(map(str, args))} exited {done.returncode}: "
                             f"{done.stderr}")
    return done


def cli_json(*args):
    return json.loads(cli(*args).stdout)


def read_csv_columns(path):
    """A trace CSV as {name: float array} (the stage column as a str array). Shortest
    round-trip decimals read back to the very doubles that were written."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, data = rows[0], rows[1:]
    out = {}
    for k, name in enumerate(header):
        values = [r[k] for r in data]
        out[name] = np.array(values) if name == "stage" else np.array([float(v) for v in values])
    return out


@pytest.fixture
def scenario_path():
    return lambda name: str(SCENARIOS / f"{name}.json")
