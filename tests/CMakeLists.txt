include(ArcidTesting)
find_package(Boost 1.74 REQUIRED COMPONENTS random)
find_package(Threads REQUIRED)

add_library(arcid_test_support STATIC support/arcs.cpp support/arcs3.cpp support/csv_rows.cpp)
target_include_directories(arcid_test_support PUBLIC support)
target_link_libraries(arcid_test_support PUBLIC arcid::core Boost::random GTest::gtest)
arcid_set_warnings(arcid_test_support)

arcid_add_test(test_core
  SOURCES core/test_status.cpp core/test_named_options.cpp core/test_csv.cpp core/test_file_io.cpp core/test_marker_io.cpp core/test_normalize.cpp core/test_residuals.cpp core/test_lines.cpp
  LIBS arcid::core)
arcid_add_test(test_fitters_circle2
  SOURCES fitters/test_circle2_registry.cpp fitters/test_circle2_identities.cpp fitters/test_circle2_statistics.cpp fitters/test_circle2_options.cpp fitters/test_circle2_w_example.cpp fitters/test_fit_termination.cpp fitters/test_circle2_svd_reference.cpp
  LIBS arcid::fitters)
arcid_add_test(test_kinematics
  SOURCES kinematics/test_dh_chain.cpp kinematics/test_rotation.cpp kinematics/test_ankle_model.cpp kinematics/test_ankle_workspace.cpp
  LIBS arcid::kinematics)
arcid_add_test(test_generators
  SOURCES generators/test_engine_and_arcs.cpp generators/test_noise.cpp generators/test_ankle_protocol.cpp
          generators/test_ankle_session.cpp
  LIBS arcid::generators Threads::Threads)

arcid_add_test(test_kinematics_robot
  SOURCES kinematics/test_robot_kinematics.cpp kinematics/test_robot_jacobian.cpp
          kinematics/test_robot_design.cpp kinematics/test_robot_tuning.cpp
          kinematics/test_robot_trajectory.cpp kinematics/test_patient_axes_input.cpp
  LIBS arcid::kinematics Boost::random)
arcid_add_test(test_fitters_fit3d
  SOURCES fitters/test_fit3d_registry.cpp fitters/test_fit3d_noisy.cpp fitters/test_plane.cpp
    fitters/test_plane_streamed.cpp    fitters/test_observability.cpp
  LIBS arcid::fitters)
arcid_add_test(test_fitters_options
  SOURCES fitters/test_options_validation.cpp fitters/test_options_by_name.cpp
  LIBS arcid::fitters)
arcid_add_test(test_fitters_axis
  SOURCES fitters/test_axis.cpp
  LIBS arcid::fitters arcid::kinematics)
arcid_add_test(test_fitters_axis_methods
  SOURCES fitters/test_axis_methods.cpp
  LIBS arcid::fitters arcid::generators)

arcid_add_test(test_interchange
  SOURCES interchange/test_json_codec.cpp
  LIBS arcid::interchange)

add_subdirectory(apps)
# The consumer example runs its method's benchmark through arcid::bench, which the sanitize
# preset does not build.
if(ARCID_BUILD_BENCH)
  add_subdirectory(install)
endif()
if(ARCID_PYTHON_ENABLED AND ARCID_PYTHON_TESTS)
  add_subdirectory(python)
endif()
arcid_add_test(test_experiments
  SOURCES experiments/test_stats.cpp experiments/test_kcr.cpp experiments/test_runner.cpp
          experiments/test_summary_columns.cpp experiments/test_study_kcr.cpp
          experiments/test_progress.cpp
          experiments/test_identification_study.cpp
          experiments/test_axis_methods.cpp
          experiments/test_study_trials.cpp
  LIBS arcid::experiments)
arcid_add_test(test_adversarial
  SOURCES experiments/test_adversarial.cpp experiments/test_adversarial_judge.cpp
          experiments/test_adversarial_expectations.cpp
  LIBS arcid::experiments)
# Under ASan a fit is ~10× slower: 2000 trials make a run as long as 20000 in Release.
if(CMAKE_CXX_FLAGS MATCHES "sanitize=address")
  set(kill_resume_trials 2000)
else()
  set(kill_resume_trials 20000)
endif()
add_test(NAME experiments.kill_resume
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/experiments/kill_resume.sh $<TARGET_FILE:arcid>
          ${kill_resume_trials})
set_tests_properties(experiments.kill_resume PROPERTIES PASS_REGULAR_EXPRESSION "byte-identical")
if(ARCID_WITH_MPI)
  add_test(NAME experiments.mpi_two_ranks
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/experiments/mpi_compare.sh $<TARGET_FILE:arcid>)
  set_tests_properties(experiments.mpi_two_ranks PROPERTIES
    PASS_REGULAR_EXPRESSION "mpi: byte-identical" TIMEOUT 600 RUN_SERIAL TRUE)
endif()
# The fuzz targets' pass rule (fuzz/run_fuzz.sh), with stand-in fuzzers: runs in every build.
add_test(NAME fuzz.pass_rule
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/check_pass_rule.sh
          ${PROJECT_SOURCE_DIR}/fuzz/run_fuzz.sh)
add_test(NAME reports.ankle_finding
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/reports/check_ankle_finding.sh $<TARGET_FILE:arcid>
          ${CMAKE_CURRENT_SOURCE_DIR}/reports/fixture/ankle-workspace)
set_tests_properties(reports.ankle_finding PROPERTIES PASS_REGULAR_EXPRESSION "ankle finding: ok")
# The report's internal helpers (finding generator, rank correlation): the tests read their headers.
arcid_add_test(test_reports
  SOURCES reports/test_findings.cpp reports/test_rank_correlation.cpp
  LIBS arcid::reports arcid::experiments)
target_include_directories(test_reports PRIVATE ${PROJECT_SOURCE_DIR}/reports/src)
# The rendered report's numbers against the fixture's CSV files (reads report.md only).
arcid_add_test(test_report_rendering
  SOURCES reports/test_report_rendering.cpp
  LIBS arcid::reports)
target_compile_definitions(test_report_rendering PRIVATE
  ARCID_REPORT_FIXTURE="${CMAKE_CURRENT_SOURCE_DIR}/reports/fixture")
add_test(NAME reports.fixture
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/reports/check_report.sh $<TARGET_FILE:arcid>
          ${CMAKE_CURRENT_SOURCE_DIR}/reports/fixture)
# The report's section registry and order (a run whose order differs from the folder names').
arcid_add_test(test_report_sections
  SOURCES reports/test_section_order.cpp
  LIBS arcid::reports arcid::experiments)
target_include_directories(test_report_sections PRIVATE ${PROJECT_SOURCE_DIR}/reports/src)
add_test(NAME reproduce.quick
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/reports/check_report.sh $<TARGET_FILE:arcid> --reproduce)
set_tests_properties(reports.fixture reproduce.quick PROPERTIES
  PASS_REGULAR_EXPRESSION "report: complete" TIMEOUT 900)

# Every documentation reference in the repository resolves (docs/conventions.md §6), and the
# checker finds the problems planted in its self-test.
find_program(ARCID_PYTHON3 NAMES python3 HINTS /usr/bin REQUIRED)
add_test(NAME docs.references
  COMMAND ${ARCID_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/check_doc_refs.py ${PROJECT_SOURCE_DIR})
add_test(NAME docs.references_self_test
  COMMAND ${ARCID_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/check_doc_refs.py --self-test)
