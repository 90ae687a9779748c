arcid_add_module(kinematics
  SOURCES src/transform.cpp src/dh_chain.cpp src/rotation.cpp src/ankle_model.cpp
          src/ankle_workspace.cpp src/robot_geometry.cpp src/robot_kinematics.cpp src/robot_jacobian.cpp
  PUBLIC_DEPS arcid::core)
