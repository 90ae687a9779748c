find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(nlohmann_json 3 REQUIRED)

execute_process(COMMAND git describe --always --dirty
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE ARCID_GIT_REVISION
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT ARCID_GIT_REVISION)
  set(ARCID_GIT_REVISION "unknown")
endif()
configure_file(src/version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)

# One file per experiment, src/exp_<name>.cpp, listed in src/experiments_list.hpp.
file(GLOB ARCID_EXPERIMENT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/exp_*.cpp)
arcid_add_module(experiments
  SOURCES
    src/stats.cpp src/kcr.cpp src/records.cpp src/output.cpp src/progress.cpp src/runner.cpp
    src/experiment_registry.cpp src/scenarios.cpp src/circle2_study.cpp
    src/robot_trajectory_csv.cpp
    src/identification_study.cpp
    src/adversarial_corpus.cpp
    ${ARCID_EXPERIMENT_SOURCES}
    ${CMAKE_CURRENT_BINARY_DIR}/version.cpp
  PUBLIC_DEPS arcid::fitters arcid::generators arcid::kinematics nlohmann_json::nlohmann_json
  PRIVATE_DEPS OpenMP::OpenMP_CXX)
