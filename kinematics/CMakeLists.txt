# Shared geometry (transforms, rotations, D-H chains; unit-free) at the top; ankle/ is the ankle
# model and its workspace (mm, degrees), robot/ the 2-DOF ankle robot (m, rad).
arcid_add_module(kinematics
  SOURCES src/transform.cpp src/dh_chain.cpp src/rotation.cpp
          src/ankle/model.cpp src/ankle/workspace.cpp
          src/robot/geometry.cpp src/robot/kinematics.cpp src/robot/jacobian.cpp
          src/robot/design.cpp src/robot/tuning.cpp src/robot/trajectory.cpp
          src/robot/patient_axes_input.cpp src/robot/design_findings.cpp
  PUBLIC_DEPS arcid::core)
