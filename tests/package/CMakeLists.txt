# The installable package (cmake/HicSimPackaging.cmake, docs/library.md): an install into a
# temporary prefix used by a find_package(hicsim) project, and the Debian package.
set(_hic_py_args "")
if(HIC_SIM_PYTHON)
  set(_hic_py_args ${Python3_EXECUTABLE} ${HIC_SIM_PYTHON_INSTALL_DIR})
endif()
add_test(NAME package.install_consumer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_install_consumer.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} $<TARGET_FILE:hic-sim> ${_hic_py_args})
find_program(HIC_DPKG_DEB dpkg-deb)
find_program(HIC_DPKG_SHLIBDEPS dpkg-shlibdeps)
if(HIC_DPKG_DEB AND HIC_DPKG_SHLIBDEPS)
  add_test(NAME package.deb
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_deb.sh ${PROJECT_BINARY_DIR}
                   ${PROJECT_VERSION} ${_hic_py_args})
endif()
set_tests_properties(package.install_consumer PROPERTIES LABELS package TIMEOUT 900)
if(TEST package.deb)
  set_tests_properties(package.deb PROPERTIES LABELS package TIMEOUT 900)
endif()
