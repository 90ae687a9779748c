find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# One source per subcommand (one line each, to keep additions conflict-free).
add_executable(arcid
  main.cpp
  process_group.cpp
  cmd_list.cpp
  cmd_fit2d.cpp
  cmd_fit3d.cpp
  cmd_identify.cpp
  cmd_axis.cpp
  cmd_ankle.cpp
  cmd_robot.cpp
  cmd_run.cpp
)
target_link_libraries(arcid PRIVATE
  arcid::fitters
  arcid::kinematics
  arcid::experiments
  arcid::reports
  CLI11::CLI11
  nlohmann_json::nlohmann_json
)
arcid_set_warnings(arcid)
if(ARCID_WITH_MPI)
  target_link_libraries(arcid PRIVATE MPI::MPI_CXX)
  target_compile_definitions(arcid PRIVATE ARCID_WITH_MPI)
endif()
install(TARGETS arcid RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
