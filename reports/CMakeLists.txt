find_package(nlohmann_json 3 REQUIRED)
arcid_add_module(reports
  SOURCES src/report.cpp src/table.cpp src/document.cpp src/gnuplot.cpp src/section_common.cpp
          src/section_fitter_comparison.cpp src/section_noise_arc_sweep.cpp
          src/section_ankle_workspace.cpp
          src/section_robot_design.cpp
          src/section_mpi_scaling.cpp
          src/section_benchmarks.cpp
          src/section_identification.cpp
          src/section_adversarial.cpp src/section_axis_methods.cpp
          src/findings.cpp
  PUBLIC_DEPS arcid::core
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
