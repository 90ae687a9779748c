arcid_add_module(fitters
  SOURCES
    src/registry.cpp
    src/circle2/moments.cpp
    src/circle2/algebraic_svd.cpp
    src/circle2/hyper.cpp
    src/circle2/kasa.cpp
  PUBLIC_DEPS arcid::core
  PRIVATE_DEPS Ceres::ceres)
