# The Python module `hicsim` (python/, docs/python.md). ON by default when pybind11, the
# Python headers and numpy are found; -DHIC_SIM_PYTHON=OFF leaves it out.
#
# The interpreter: Debian's /usr/bin/python3 (with python3-numpy, -pandas, -pytest) unless
# -DPython3_EXECUTABLE=... names another; a pyenv or venv python first on PATH usually lacks
# numpy and its extension modules would not load in /usr/bin/python3.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter for the hicsim module")
endif()
find_package(Python3 QUIET COMPONENTS Interpreter Development.Module NumPy)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
set(_hic_python_found OFF)
if(Python3_FOUND AND pybind11_FOUND AND NOT HIC_SIM_FUZZ)  # not in the sanitizer build
  set(_hic_python_found ON)
endif()
option(HIC_SIM_PYTHON "Build the Python module hicsim (needs pybind11, Python headers, numpy)"
       ${_hic_python_found})

if(HIC_SIM_PYTHON)
  if(NOT _hic_python_found)
    message(FATAL_ERROR "HIC_SIM_PYTHON is ON but pybind11, the Python headers or numpy were not "
                        "found (Debian: pybind11-dev python3-dev python3-numpy)")
  endif()
  # Where the module goes under the install prefix: the interpreter's platform site
  # directory relative to its base (Debian: lib/python3/dist-packages).
  execute_process(
    COMMAND ${Python3_EXECUTABLE} -c
      "import sysconfig; s = 'deb_system' if 'deb_system' in sysconfig.get_scheme_names() else 'posix_prefix'; print(sysconfig.get_path('platlib', s, vars={'platbase': '.', 'base': '.'}))"
    OUTPUT_VARIABLE _hic_site OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
  string(REGEX REPLACE "^\\./" "" _hic_site "${_hic_site}")
  set(HIC_SIM_PYTHON_INSTALL_DIR "${_hic_site}" CACHE STRING
      "Directory of the hicsim package, relative to the install prefix")
  message(STATUS "hicsim Python module: ${Python3_EXECUTABLE}, installs to "
                 "<prefix>/${HIC_SIM_PYTHON_INSTALL_DIR}")
  add_subdirectory(python)
endif()
