arcid_add_module(kinematics
  SOURCES src/transform.cpp src/dh_chain.cpp src/rotation.cpp src/ankle_model.cpp
          src/ankle_workspace.cpp
          src/robot_geometry.cpp src/robot_kinematics.cpp src/robot_jacobian.cpp
          src/robot_design.cpp src/robot_tuning.cpp src/robot_trajectory.cpp
          src/patient_axes_input.cpp src/design_findings.cpp
  PUBLIC_DEPS arcid::core)
