#include "arcid/generators/noise.hpp"

#include <boost/random/bernoulli_distribution.hpp>
#include <boost/random/normal_distribution.hpp>
#include <boost/random/student_t_distribution.hpp>
#include <boost/random/uniform_real_distribution.hpp>
#include <cmath>
#include <numbers>

namespace arcid::gen {
namespace {

bool finite_nonnegative(double v) { return std::isfinite(v) && v >= 0.0; }

// One coordinate's noise for the kinds whose coordinates are independent and identically scaled
// up to `sigma` (all but the outlier decision and quantisation, handled by the caller).
double draw(const NoiseModel& noise, double sigma, Engine& engine) {
  switch (noise.kind) {
    case NoiseModel::Kind::uniform: {
      const double half_width = sigma * std::numbers::sqrt3;
      return boost::random::uniform_real_distribution<double>(-half_width, half_width)(engine);
    }
    case NoiseModel::Kind::student_t:
      return sigma * boost::random::student_t_distribution<double>(noise.dof)(engine);
    default:
      return boost::random::normal_distribution<double>(0.0, sigma)(engine);
  }
}

template <int Dim>
void add_noise_impl(const Eigen::Matrix<double, Dim, Eigen::Dynamic>& exact,
                    const NoiseModel& noise, Engine& engine,
                    Eigen::Matrix<double, Dim, Eigen::Dynamic>& points,
                    Eigen::Array<bool, Eigen::Dynamic, 1>& outlier) {
  points = exact;
  outlier.setConstant(exact.cols(), false);
  if (!validate(noise).empty()) {
    points.setConstant(kNaN);
    return;
  }
  boost::random::bernoulli_distribution<double> is_outlier(noise.outlier_fraction);
  for (Eigen::Index j = 0; j < exact.cols(); ++j) {
    double scale = 1.0;
    if (noise.kind == NoiseModel::Kind::outlier_mixture) {
      outlier(j) = is_outlier(engine);
      if (outlier(j)) scale = noise.outlier_scale;
    }
    for (int k = 0; k < Dim; ++k) {
      const double sigma =
          noise.kind == NoiseModel::Kind::anisotropic ? noise.sigma_xyz(k) : noise.sigma * scale;
      // σ = 0 would still consume a draw; skip it so that noise-free data stays exact.
      if (sigma > 0.0) points(k, j) += draw(noise, sigma, engine);
      if (noise.kind == NoiseModel::Kind::quantized) {
        points(k, j) = noise.resolution * std::round(points(k, j) / noise.resolution);
      }
    }
  }
}

}  // namespace

NoiseModel NoiseModel::gaussian(double sigma) {
  NoiseModel n;
  n.kind = Kind::gaussian;
  n.sigma = sigma;
  return n;
}

NoiseModel NoiseModel::anisotropic(const Eigen::Vector3d& sigma_xyz) {
  NoiseModel n;
  n.kind = Kind::anisotropic;
  n.sigma_xyz = sigma_xyz;
  return n;
}

NoiseModel NoiseModel::uniform(double sigma) {
  NoiseModel n = gaussian(sigma);
  n.kind = Kind::uniform;
  return n;
}

NoiseModel NoiseModel::student_t(double scale, double dof) {
  NoiseModel n = gaussian(scale);
  n.kind = Kind::student_t;
  n.dof = dof;
  return n;
}

NoiseModel NoiseModel::outlier_mixture(double sigma, double fraction, double scale) {
  NoiseModel n = gaussian(sigma);
  n.kind = Kind::outlier_mixture;
  n.outlier_fraction = fraction;
  n.outlier_scale = scale;
  return n;
}

NoiseModel NoiseModel::quantized(double resolution, double sigma) {
  NoiseModel n = gaussian(sigma);
  n.kind = Kind::quantized;
  n.resolution = resolution;
  return n;
}

std::string_view to_string(NoiseModel::Kind kind) {
  switch (kind) {
    case NoiseModel::Kind::gaussian:
      return "gaussian";
    case NoiseModel::Kind::anisotropic:
      return "anisotropic";
    case NoiseModel::Kind::uniform:
      return "uniform";
    case NoiseModel::Kind::student_t:
      return "student_t";
    case NoiseModel::Kind::outlier_mixture:
      return "outlier_mixture";
    case NoiseModel::Kind::quantized:
      return "quantized";
  }
  return "unknown";
}

std::string_view validate(const NoiseModel& noise) {
  switch (noise.kind) {
    case NoiseModel::Kind::anisotropic:
      if (!noise.sigma_xyz.allFinite() || (noise.sigma_xyz.array() < 0.0).any()) {
        return "anisotropic noise needs finite sigma_xyz >= 0";
      }
      return {};
    case NoiseModel::Kind::student_t:
      if (!(std::isfinite(noise.dof) && noise.dof > 0.0)) return "student_t needs dof > 0";
      break;
    case NoiseModel::Kind::outlier_mixture:
      if (!(noise.outlier_fraction >= 0.0 && noise.outlier_fraction <= 1.0)) {
        return "outlier_fraction must lie in [0, 1]";
      }
      if (!finite_nonnegative(noise.outlier_scale)) return "outlier_scale must be finite and >= 0";
      break;
    case NoiseModel::Kind::quantized:
      if (!(std::isfinite(noise.resolution) && noise.resolution > 0.0)) {
        return "quantized noise needs resolution > 0";
      }
      break;
    default:
      break;
  }
  if (!finite_nonnegative(noise.sigma)) return "sigma must be finite and >= 0";
  return {};
}

NoisyPoints2 add_noise(const Eigen::Matrix2Xd& exact, const NoiseModel& noise, Engine& engine) {
  NoisyPoints2 out;
  add_noise_impl<2>(exact, noise, engine, out.points, out.outlier);
  return out;
}

NoisyPoints3 add_noise(const Eigen::Matrix3Xd& exact, const NoiseModel& noise, Engine& engine) {
  NoisyPoints3 out;
  add_noise_impl<3>(exact, noise, engine, out.points, out.outlier);
  return out;
}

}  // namespace arcid::gen
