find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(nlohmann_json 3 REQUIRED)

execute_process(COMMAND git describe --always --dirty
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE ARCID_GIT_REVISION
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT ARCID_GIT_REVISION)
  set(ARCID_GIT_REVISION "unknown")
endif()
configure_file(src/version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)

arcid_add_module(experiments
  SOURCES
    src/stats.cpp src/kcr.cpp src/records.cpp src/output.cpp src/progress.cpp src/runner.cpp
    src/experiment_registry.cpp src/scenarios.cpp src/circle2_study.cpp
    src/exp_fitter_comparison.cpp
    src/exp_noise_arc_sweep.cpp
    src/exp_ankle_workspace.cpp
    src/exp_robot_design.cpp
    src/robot_trajectory_csv.cpp
    src/identification_study.cpp
    src/exp_identification.cpp
    src/exp_observability.cpp
    src/adversarial_corpus.cpp
    src/exp_adversarial.cpp
    src/exp_axis_methods.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/version.cpp
  PUBLIC_DEPS arcid::fitters arcid::generators arcid::kinematics nlohmann_json::nlohmann_json
  PRIVATE_DEPS OpenMP::OpenMP_CXX)
