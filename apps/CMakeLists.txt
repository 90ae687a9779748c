find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_executable(arcid main.cpp cmd_list.cpp cmd_fit2d.cpp cmd_ankle.cpp cmd_robot.cpp)
target_link_libraries(arcid PRIVATE arcid::fitters arcid::kinematics CLI11::CLI11 nlohmann_json::nlohmann_json)
arcid_set_warnings(arcid)
install(TARGETS arcid RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
