# The example notebooks of docs/examples/ run: `jupyter nbconvert --execute` (Debian
# jupyter-nbconvert, python3-nbformat, python3-ipykernel; scripts/install-deps.sh installs them,
# so in CI this runs). Skipped, saying why, only when that tool is missing here.
import importlib.util
import json
import os
import shutil
import subprocess
import sys

import pytest

from conftest import SOURCE_DIR

NOTEBOOKS = sorted((SOURCE_DIR / "docs" / "examples").glob("*.ipynb"))


def nbconvert():
    """The nbconvert command, or a skip naming what is missing."""
    missing = [m for m in ("nbconvert", "nbformat", "ipykernel", "matplotlib")
               if importlib.util.find_spec(m) is None]
    if missing:
        pytest.skip(f"needs {', '.join(missing)} (Debian jupyter-nbconvert python3-nbformat "
                    "python3-ipykernel python3-matplotlib; scripts/install-deps.sh)")
    tool = shutil.which("jupyter-nbconvert")
    return [tool] if tool else [sys.executable, "-m", "nbconvert"]


def test_there_is_an_example_notebook():
    assert [n.name for n in NOTEBOOKS] == ["fig5_damping_study.ipynb"]


@pytest.mark.parametrize("notebook", NOTEBOOKS, ids=lambda p: p.name)
def test_the_notebook_executes(tmp_path, notebook):
    command = nbconvert() + ["--to", "notebook", "--execute", "--output-dir", str(tmp_path),
                             "--ExecutePreprocessor.timeout=300",
                             "--ExecutePreprocessor.kernel_name=python3", str(notebook)]
    env = dict(os.environ, JUPYTER_PLATFORM_DIRS="1")
    env.pop("MPLBACKEND", None)  # the kernel's inline backend draws the figures as PNG
    done = subprocess.run(command, capture_output=True, text=True, env=env,
                          cwd=notebook.parent)
    assert done.returncode == 0, done.stderr[-4000:]
    executed = json.loads((tmp_path / notebook.name).read_text())
    outputs = [o for c in executed["cells"] if c["cell_type"] == "code" for o in c["outputs"]]
    assert not [o for o in outputs if o["output_type"] == "error"]
    images = [o for o in outputs if "image/png" in o.get("data", {})]
    tables = [o for o in outputs if "text/html" in o.get("data", {})]
    assert len(images) >= 3, "the plots were not drawn"
    assert len(tables) >= 3, "the HTML forms (scenario, report, run) did not show"
