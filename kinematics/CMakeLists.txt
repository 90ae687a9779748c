arcid_add_module(kinematics
  SOURCES src/transform.cpp src/dh_chain.cpp src/rotation.cpp src/ankle_model.cpp
  PUBLIC_DEPS arcid::core)
