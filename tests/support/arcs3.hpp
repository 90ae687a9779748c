// 3D point sets for tests: exact arcs of circles in space and random circles (Boost.Random, the
// engine passed explicitly).
#pragma once

#include <Eigen/Core>
#include <boost/random/mersenne_twister.hpp>

#include "arcid/core/types.hpp"

namespace arcid::test {

// n points evenly spaced (endpoints included) on the arc from `start` over `span` radians,
// angles measured from the first in-plane basis vector; increasing angle is a right-handed
// rotation about circle.normal, so the points run counter-clockwise seen from +normal.
Eigen::Matrix3Xd arc3_points(const Circle3& circle, double start, double span, int n);

// A random circle: centre uniform in [−100, 100]³, normal uniform on the sphere, radius
// log-uniform in [0.1, 1000].
Circle3 random_circle3(boost::random::mt19937_64& engine);

}  // namespace arcid::test
