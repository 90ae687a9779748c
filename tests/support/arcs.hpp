// Point sets for tests: exact arcs and seeded Gaussian noise. Tests build their own data here so
// fitter tests do not depend on the generators module.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string_view>

#include "arcid/core/types.hpp"

namespace arcid::test {

// n points evenly spaced (endpoints included) on the arc from `start` over `span` radians.
Eigen::Matrix2Xd arc_points(const Circle2& circle, double start, double span, int n);

// Adds i.i.d. N(0, σ²) to every coordinate (Boost.Random: the same numbers on every platform).
Eigen::Matrix2Xd add_noise(const Eigen::Matrix2Xd& points, double sigma, std::uint64_t seed);
Eigen::Matrix3Xd add_noise(const Eigen::Matrix3Xd& points, double sigma, std::uint64_t seed);

// A seed derived from a fixed global seed and a test's name, printed by tests on failure, so a
// case can be replayed on its own (cf. PoseLib tests/test_rng.h).
std::uint64_t seed_for(std::string_view test_name);

}  // namespace arcid::test
