arcid_add_module(core
  SOURCES src/status.cpp src/types.cpp src/lines.cpp src/normalize.cpp src/residuals.cpp src/csv.cpp src/markers.cpp src/marker_io.cpp
          src/file_io.cpp src/length_unit.cpp src/named_options.cpp
  PUBLIC_DEPS Eigen3::Eigen)
