arcid_add_module(fitters
  SOURCES
    src/registry.cpp
    src/circle2/moments.cpp
    src/circle2/algebraic_svd.cpp
    src/circle2/hyper.cpp
    src/circle2/kasa.cpp
    src/circle2/start.cpp
    src/circle2/geometric.cpp
    src/circle2/pratt.cpp
    src/circle2/taubin.cpp
    src/circle2/thomas.cpp
    src/circle2/riemann.cpp
    src/circle2/karimaki.cpp
    src/circle2/lm.cpp
    src/circle2/trust_region.cpp
    src/circle2/landau.cpp
    src/plane/plane_common.cpp
    src/plane/svd.cpp
    src/plane/lm.cpp
    src/plane/tsvd_gn.cpp
    src/circle3/constrained.cpp
    src/circle3/projected.cpp
    src/circle3/geometric3d.cpp
    src/observability.cpp
    src/axis.cpp
  PUBLIC_DEPS arcid::core
  PRIVATE_DEPS Ceres::ceres)
