arcid_add_module(kinematics
  SOURCES src/transform.cpp
  PUBLIC_DEPS arcid::core)
