# Installing hicsim like a Python package (pyproject.toml, setup.py): pip into a venv with the
# system's site packages, offline and without build isolation; a wheel with python3 -m build;
# one version; a clear error for a module built for another Python.
import os
import pathlib
import shutil
import subprocess
import sys
import zipfile

import pytest

import hicsim
from conftest import SCENARIOS, SOURCE_DIR

BUILD_DIR = os.environ.get("HIC_SIM_BUILD_DIR")  # CTest's build: reused, not rebuilt


def clean_env(**extra):
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH",)}
    env.update(PIP_NO_INDEX="1", PIP_DISABLE_PIP_VERSION_CHECK="1", **extra)
    if BUILD_DIR:
        env["HIC_SIM_CMAKE_BUILD_DIR"] = BUILD_DIR
    return env


def test_version_has_one_source():
    text = (SOURCE_DIR / "CMakeLists.txt").read_text()
    assert f"project(hic-sim VERSION {hicsim.__version__} " in text


@pytest.mark.skipif(not BUILD_DIR, reason="needs CTest's build directory")
def test_pip_installs_into_a_venv_offline(tmp_path):
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", str(venv)],
                   check=True)
    python = venv / "bin" / "python"
    subprocess.run([str(python), "-m", "pip", "install", "-q", "--no-build-isolation",
                    str(SOURCE_DIR)], check=True, env=clean_env(), cwd=tmp_path)
    code = ("import hicsim, sys; r = hicsim.run(hicsim.Scenario.load(sys.argv[1])); "
            "print(hicsim.__file__); print(hicsim.__version__); print(r.outcome)")
    done = subprocess.run([str(python), "-c", code, str(SCENARIOS / "fig2_resistive.json")],
                          check=True, capture_output=True, text=True, env=clean_env(),
                          cwd=tmp_path)
    where, version, outcome = done.stdout.split()
    assert pathlib.Path(where).is_relative_to(venv)
    assert version == hicsim.__version__
    assert outcome == "completed"


@pytest.mark.skipif(not BUILD_DIR, reason="needs CTest's build directory")
def test_a_wheel_builds_offline(tmp_path):
    subprocess.run([sys.executable, "-m", "build", "--no-isolation", "--wheel", "--outdir",
                    str(tmp_path), str(SOURCE_DIR)], check=True, env=clean_env(),
                   capture_output=True)
    wheels = list(tmp_path.glob("hicsim-*.whl"))
    assert [w.name.split("-")[1] for w in wheels] == [hicsim.__version__]
    tag = sys.implementation.cache_tag.replace("cpython-", "cp")
    assert f"-{tag}-" in wheels[0].name
    names = zipfile.ZipFile(wheels[0]).namelist()
    for member in ("hicsim/__init__.py", "hicsim/py.typed", "hicsim/_core.pyi"):
        assert member in names
    assert any(n.startswith("hicsim/_core.cpython-") and n.endswith(".so") for n in names)


def test_a_module_built_for_another_python_says_so(tmp_path):
    package = tmp_path / "hicsim"
    shutil.copytree(pathlib.Path(hicsim.__file__).parent, package)
    for so in package.glob("_core.*.so"):
        so.rename(package / "_core.cpython-399-x86_64-linux-gnu.so")
    done = subprocess.run([sys.executable, "-c", "import hicsim"], capture_output=True,
                          text=True, env=dict(clean_env(), PYTHONPATH=str(tmp_path)))
    assert done.returncode != 0
    running = f"{sys.version_info.major}.{sys.version_info.minor}"
    assert "built for cpython 3.99, but this is cpython " + running in done.stderr
    assert "circular import" not in done.stderr
