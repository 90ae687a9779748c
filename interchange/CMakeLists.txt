find_package(nlohmann_json 3 REQUIRED)
arcid_add_module(interchange
  SOURCES src/json_codec.cpp
  PUBLIC_DEPS arcid::fitters arcid::kinematics nlohmann_json::nlohmann_json)
