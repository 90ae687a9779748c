find_package(Boost 1.74 REQUIRED COMPONENTS random)

arcid_add_module(generators
  SOURCES src/engine.cpp src/noise.cpp src/arcs.cpp src/ankle_protocol.cpp src/ankle_session.cpp
          src/hinge_markers.cpp
  PUBLIC_DEPS arcid::core arcid::kinematics Boost::random)
