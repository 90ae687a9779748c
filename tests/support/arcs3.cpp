#include "arcs3.hpp"

#include <Eigen/Geometry>
#include <boost/random/normal_distribution.hpp>
#include <boost/random/uniform_real_distribution.hpp>
#include <cmath>

namespace arcid::test {

Eigen::Matrix3Xd arc3_points(const Circle3& circle, double start, double span, int n) {
  const Eigen::Vector3d normal = circle.normal.normalized();
  Eigen::Index least = 0;
  normal.cwiseAbs().minCoeff(&least);
  const Eigen::Vector3d e1 = normal.cross(Eigen::Vector3d::Unit(least)).normalized();
  const Eigen::Vector3d e2 = normal.cross(e1);
  Eigen::Matrix3Xd p(3, n);
  for (int i = 0; i < n; ++i) {
    const double t = start + span * (n == 1 ? 0.0 : static_cast<double>(i) / (n - 1));
    p.col(i) = circle.center + circle.radius * (std::cos(t) * e1 + std::sin(t) * e2);
  }
  return p;
}

Circle3 random_circle3(boost::random::mt19937_64& engine) {
  boost::random::uniform_real_distribution<double> position(-100.0, 100.0);
  boost::random::normal_distribution<double> gauss(0.0, 1.0);
  boost::random::uniform_real_distribution<double> log_radius(std::log(0.1), std::log(1000.0));
  Circle3 c;
  c.center = Eigen::Vector3d(position(engine), position(engine), position(engine));
  Eigen::Vector3d n(gauss(engine), gauss(engine), gauss(engine));
  c.normal = n.normalized();
  c.radius = std::exp(log_radius(engine));
  return c;
}

}  // namespace arcid::test
