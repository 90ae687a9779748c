#include "arcs.hpp"

#include <boost/random/mersenne_twister.hpp>
#include <boost/random/normal_distribution.hpp>
#include <cmath>

namespace arcid::test {
namespace {
template <int Dim>
Eigen::Matrix<double, Dim, Eigen::Dynamic> noisy(
    const Eigen::Matrix<double, Dim, Eigen::Dynamic>& points, double sigma, std::uint64_t seed) {
  boost::random::mt19937_64 engine(seed);
  boost::random::normal_distribution<double> normal(0.0, sigma);
  Eigen::Matrix<double, Dim, Eigen::Dynamic> out = points;
  for (Eigen::Index j = 0; j < out.cols(); ++j) {
    for (int i = 0; i < Dim; ++i) out(i, j) += normal(engine);
  }
  return out;
}
}  // namespace

Eigen::Matrix2Xd arc_points(const Circle2& circle, double start, double span, int n) {
  Eigen::Matrix2Xd p(2, n);
  for (int i = 0; i < n; ++i) {
    const double t = start + span * (n == 1 ? 0.0 : static_cast<double>(i) / (n - 1));
    p.col(i) = circle.center + circle.radius * Eigen::Vector2d(std::cos(t), std::sin(t));
  }
  return p;
}

Eigen::Matrix2Xd add_noise(const Eigen::Matrix2Xd& points, double sigma, std::uint64_t seed) {
  return noisy<2>(points, sigma, seed);
}
Eigen::Matrix3Xd add_noise(const Eigen::Matrix3Xd& points, double sigma, std::uint64_t seed) {
  return noisy<3>(points, sigma, seed);
}

std::uint64_t seed_for(std::string_view test_name) {
  // FNV-1a of the name mixed with the suite's global seed.
  constexpr std::uint64_t kGlobalSeed = 20261213;
  std::uint64_t h = 1469598103934665603ULL ^ kGlobalSeed;
  for (const char c : test_name) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ULL;
  }
  return h;
}

}  // namespace arcid::test
