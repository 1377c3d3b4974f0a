include(GoogleTest)

# hic_add_gtest(NAME test_x SOURCES a.cpp b.cpp LIBS hic_algebra)
# One GoogleTest executable per area; CTest sees each test case (gtest_discover_tests).
function(hic_add_gtest)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} hic_warnings GTest::gtest_main)
  target_compile_definitions(${T_NAME} PRIVATE
    HIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}" HIC_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${T_NAME} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()

# CLI tests run the built executable: tests/cli/*.sh get HIC_SIM and the source dir.
set(HIC_SIM_EXE $<TARGET_FILE:hic-sim>)

foreach(area algebra model expr scenario sim engine io analysis cli golden vsmfc fuzz sweep python package)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
