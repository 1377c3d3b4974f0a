"""Builds hicsim's compiled part through CMake (pyproject.toml; docs/python.md, "pip").

The extension is CMake's target hicsim_core, built for the Python running this script
(-DPython3_EXECUTABLE). The CMake build directory is HIC_SIM_CMAKE_BUILD_DIR when set (an
existing build is reused as it is), else build-pip/ in the source tree. The version is
CMakeLists.txt's project(VERSION), hicsim.__version__'s one source.
"""
import os
import pathlib
import re
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

SOURCE = pathlib.Path(__file__).resolve().parent


def project_version():
    text = (SOURCE / "CMakeLists.txt").read_text()
    return re.search(r"project\(hic-sim VERSION ([0-9.]+)", text).group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = pathlib.Path(os.environ.get("HIC_SIM_CMAKE_BUILD_DIR", SOURCE / "build-pip"))
        cmake = shutil.which("cmake") or "cmake"
        if not (build / "CMakeCache.txt").exists():
            subprocess.run([cmake, "-S", str(SOURCE), "-B", str(build),
                            "-DCMAKE_BUILD_TYPE=Release", "-DHIC_SIM_PYTHON=ON",
                            f"-DPython3_EXECUTABLE={sys.executable}"], check=True)
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 1))
        subprocess.run([cmake, "--build", str(build), "-j", jobs, "--target", "hicsim_core"],
                       check=True)
        built = sorted((build / "python" / "hicsim").glob("_core*.so"))
        if not built:
            raise RuntimeError(f"CMake built no hicsim/_core*.so in {build}/python")
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        if built[-1].name != target.name:
            raise RuntimeError(f"{built[-1]} is built for another Python than {sys.executable} "
                               f"({target.name}): use another HIC_SIM_CMAKE_BUILD_DIR")
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built[-1], target)


setup(
    version=project_version(),
    packages=["hicsim"],
    package_dir={"hicsim": "python/hicsim"},
    package_data={"hicsim": ["py.typed", "_core.pyi"]},
    ext_modules=[Extension("hicsim._core", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    options={"build": {"build_base": "build-pip/setuptools"}},
)
