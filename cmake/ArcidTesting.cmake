find_package(GTest REQUIRED)
include(GoogleTest)

# One GoogleTest executable per call; every TEST becomes its own CTest case.
function(arcid_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} arcid_test_support GTest::gtest_main)
  arcid_set_warnings(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/tests")
  # 600 s: the heaviest Monte Carlo tests take ~2 min under ASan on 2 busy cores; a hang still
  # fails instead of stalling CI.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()
