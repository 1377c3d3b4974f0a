# `cmake --install build --prefix P` and `cpack -G DEB` (docs/library.md):
#   P/bin/hic-sim                              the CLI (src/cli/CMakeLists.txt)
#   P/lib/libhic_*.a                           the layer libraries
#   P/include/hicsim/<layer>/*.h               their public headers, same relative paths
#   P/lib/cmake/hicsim/hicsimConfig.cmake      find_package(hicsim): target hicsim::hicsim
#   P/share/hic-sim/{schemas,scenarios,models} the JSON Schema, the shipped scenarios, their URDFs
#   P/share/doc/hic-sim                        README.md, docs/*.md, copyright
#   P/<site dir>/hicsim                        the Python module (cmake/HicSimPython.cmake)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(HIC_SIM_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/hicsim)
set(HIC_SIM_INCLUDE_INSTALL_DIR ${CMAKE_INSTALL_INCLUDEDIR}/hicsim)  # = hic_common's INSTALL_INTERFACE
set(HIC_SIM_DATA_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/hic-sim)

# The libraries: every hic_* target hic_core reaches, so a layer added later is exported too.
function(hic_collect_libraries target out)
  set(found ${${out}})
  get_target_property(links ${target} INTERFACE_LINK_LIBRARIES)
  if(NOT links)
    set(links "")
  endif()
  foreach(link ${links})
    string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" link "${link}")
    if(link MATCHES "^hic_" AND TARGET ${link} AND NOT link IN_LIST found)
      list(APPEND found ${link})
      hic_collect_libraries(${link} found)
    endif()
  endforeach()
  set(${out} ${found} PARENT_SCOPE)
endfunction()
set(HIC_SIM_LIBRARIES hic_core)
hic_collect_libraries(hic_core HIC_SIM_LIBRARIES)
foreach(lib ${HIC_SIM_LIBRARIES})
  string(REGEX REPLACE "^hic_" "" name ${lib})
  set_target_properties(${lib} PROPERTIES EXPORT_NAME ${name})
endforeach()

# hicsim::hicsim: everything a program embedding the simulator links against.
add_library(hicsim INTERFACE)
add_library(hicsim::hicsim ALIAS hicsim)
target_link_libraries(hicsim INTERFACE hic_core)

install(TARGETS hicsim ${HIC_SIM_LIBRARIES} EXPORT hicsimTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
        INCLUDES DESTINATION ${HIC_SIM_INCLUDE_INSTALL_DIR})
install(EXPORT hicsimTargets NAMESPACE hicsim:: DESTINATION ${HIC_SIM_CMAKE_INSTALL_DIR}
        COMPONENT dev)

# Public headers: the entry points below and every project header they include, found by
# reading their #include "..." lines (so the CLI's and the loader's private headers stay out).
set(HIC_SIM_PUBLIC_HEADERS
  common/error.h
  engine/simulation.h
  scenario_loader/scenario_loader.h analysis/run_report.h trace/trace_reader.h trace/trace_writer.h
  scenario_loader/builtin_scenarios.h json/json_document.h
  algebra/impedance_parser.h algebra/duality.h
  analysis/analysis_report.h analysis/duality_report.h analysis/trace_diff.h
  analysis/diff_report_format.h analysis/run_pipeline.h)
function(hic_header_closure out)
  set(todo ${ARGN})
  set(done "")
  while(todo)
    list(POP_FRONT todo header)
    if(header IN_LIST done)
      continue()
    endif()
    list(APPEND done ${header})
    file(STRINGS ${PROJECT_SOURCE_DIR}/src/${header} lines REGEX "^#include \"")
    foreach(line ${lines})
      string(REGEX REPLACE "^#include \"([^\"]+)\".*$" "\\1" included "${line}")
      if(EXISTS ${PROJECT_SOURCE_DIR}/src/${included})
        list(APPEND todo ${included})
      endif()
    endforeach()
  endwhile()
  set(${out} ${done} PARENT_SCOPE)
endfunction()
hic_header_closure(_hic_headers ${HIC_SIM_PUBLIC_HEADERS})
foreach(header ${_hic_headers})
  get_filename_component(dir ${header} DIRECTORY)
  install(FILES ${PROJECT_SOURCE_DIR}/src/${header} DESTINATION ${HIC_SIM_INCLUDE_INSTALL_DIR}/${dir}
          COMPONENT dev)
endforeach()
install(FILES ${PROJECT_BINARY_DIR}/src/generated/hic/version.h
        DESTINATION ${HIC_SIM_INCLUDE_INSTALL_DIR}/hic COMPONENT dev)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/schemas/ DESTINATION ${HIC_SIM_DATA_INSTALL_DIR}/schemas
        COMPONENT runtime FILES_MATCHING PATTERN "*.json")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios/ DESTINATION ${HIC_SIM_DATA_INSTALL_DIR}/scenarios
        COMPONENT runtime FILES_MATCHING PATTERN "*.json")
# The URDF models beside them: the shipped scenarios name ../models/*.urdf.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models/ DESTINATION ${HIC_SIM_DATA_INSTALL_DIR}/models
        COMPONENT runtime FILES_MATCHING PATTERN "*.urdf")
# The documentation (the metrics, formats and exit codes the tools refer to) and the
# copyright file Debian's policy asks for, in share/doc/hic-sim.
file(GLOB _hic_docs ${PROJECT_SOURCE_DIR}/docs/*.md)
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${_hic_docs} ${PROJECT_SOURCE_DIR}/packaging/copyright
        DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT runtime)

# The packages the exported targets name; a layer with another dependency appends its
# find_dependency(...) line here.
set_property(GLOBAL APPEND PROPERTY HIC_SIM_PACKAGE_DEPENDENCIES
  "find_dependency(Eigen3 3.3 NO_MODULE)"
  "find_dependency(SUNDIALS 6.0)"
  "find_dependency(nlohmann_json 3.9)"
  "find_dependency(valijson)"
  "find_dependency(muparser)"
  "find_dependency(urdfdom)"
  "find_dependency(orocos_kdl)"
  "find_dependency(Threads)")
get_property(_hic_dependencies GLOBAL PROPERTY HIC_SIM_PACKAGE_DEPENDENCIES)
list(JOIN _hic_dependencies "\n" HIC_SIM_FIND_DEPENDENCIES)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/hicsimConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cmake/hicsimConfig.cmake
  INSTALL_DESTINATION ${HIC_SIM_CMAKE_INSTALL_DIR}
  PATH_VARS HIC_SIM_DATA_INSTALL_DIR HIC_SIM_INCLUDE_INSTALL_DIR)
# 0.x: a minor version may break the API.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/hicsimConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/hicsimConfig.cmake
              ${PROJECT_BINARY_DIR}/cmake/hicsimConfigVersion.cmake
        DESTINATION ${HIC_SIM_CMAKE_INSTALL_DIR} COMPONENT dev)

# --- cpack -G DEB --------------------------------------------------------------------------
# One package, hic-sim: the CLI, the Python module, the data and the C++ library. Runtime
# Depends come from dpkg-shlibdeps (the libmuparser, urdfdom, KDL, libstdc++ runtime
# libraries the binary and the module load; SUNDIALS is linked statically) and libnlopt0 (loaded
# by dlopen, below); the -dev packages a C++ consumer needs to
# compile against the headers are Suggests.
set(CPACK_PACKAGE_NAME hic-sim)
set(CPACK_PACKAGE_VENDOR "hic-sim")
set(CPACK_PACKAGE_CONTACT "hic-sim maintainers <hic-sim@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
# The extended description, lines under 80 columns (lintian).
set(CPACK_PACKAGE_DESCRIPTION "hic-sim simulates hybrid impedance control (HIC) of robot manipulators
from JSON scenarios: a port or a URDF serial chain against environments and
contact, with the duality principle and sampled-data stability checked, runs
traced to CSV, parameter sweeps, frequency-response analysis and plots. It
ships the hic-sim command line, the Python module hicsim, the C++ libraries
with their CMake package, the shipped scenarios with their models, and the
documentation.")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # hic-sim_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_STRIP_FILES ON)  # Debian policy 10.1 (lintian: unstripped-binary-or-object)
# What lintian asks of a native package beside the copyright file: a changelog, compressed
# with gzip -9n (reproducible: no name, no time stamp), and the overrides with their reasons.
configure_file(${PROJECT_SOURCE_DIR}/packaging/changelog.in ${PROJECT_BINARY_DIR}/packaging/changelog @ONLY)
find_program(HIC_GZIP gzip REQUIRED)
execute_process(COMMAND ${HIC_GZIP} -9nc ${PROJECT_BINARY_DIR}/packaging/changelog
                OUTPUT_FILE ${PROJECT_BINARY_DIR}/packaging/changelog.gz COMMAND_ERROR_IS_FATAL ANY)
install(FILES ${PROJECT_BINARY_DIR}/packaging/changelog.gz DESTINATION ${CMAKE_INSTALL_DOCDIR}
        COMPONENT runtime)
install(FILES ${PROJECT_SOURCE_DIR}/packaging/lintian-overrides
        DESTINATION ${CMAKE_INSTALL_DATADIR}/lintian/overrides RENAME hic-sim COMPONENT runtime)
# NLopt is loaded by dlopen (src/impedance_design/nlopt_library.h), so dpkg-shlibdeps does not
# see it: named here, at the version find_package asks for.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libnlopt0 (>= 2.7)")
if(HIC_SIM_PYTHON)
  # The module is built for this interpreter's ABI (cpython-3XY).
  math(EXPR _hic_next_minor "${Python3_VERSION_MINOR} + 1")
  set(CPACK_DEBIAN_PACKAGE_DEPENDS
      "python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}), python3 (<< ${Python3_VERSION_MAJOR}.${_hic_next_minor}), python3-numpy, ${CPACK_DEBIAN_PACKAGE_DEPENDS}")
  set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "python3-pandas")
endif()
set(CPACK_DEBIAN_PACKAGE_SUGGESTS
    "cmake, g++, libeigen3-dev, libsundials-dev, nlohmann-json3-dev, libvalijson-dev, libmuparser-dev")
set(CPACK_GENERATOR TGZ)
include(CPack)
