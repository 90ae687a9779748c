// Measurement-noise models for the generators. Noise is added independently to every coordinate
// of every point (except the outlier mixture, which decides per point). Units are those of the
// points (the ankle model: millimetres). Every σ below is a standard deviation unless stated.
//
// Default σ for the ankle protocol: 0.04 in model units (mm), the literal reading of the seed;
// 0.4 mm (= 0.04 cm) is the digitizer-realistic case (MicroScribe-class accuracy), see
// docs/kinematics.md §4.2 and ankle_protocol.hpp.
#pragma once

#include <Eigen/Core>
#include <string_view>

#include "arcid/core/types.hpp"
#include "arcid/generators/engine.hpp"

namespace arcid::gen {

struct NoiseModel {
  enum class Kind {
    gaussian,     // N(0, σ²) on each coordinate
    anisotropic,  // N(0, σ_k²) on coordinate k (x, y, z); 2D points use σ_x, σ_y
    uniform,      // uniform on [−σ√3, σ√3]: standard deviation σ
    student_t,    // σ·T_ν: heavy tails; σ is the scale (std σ·√(ν/(ν−2)) for ν > 2)
    outlier_mixture,  // per point: with probability 1 − f N(0, σ²) on each coordinate, with
                      // probability f (an outlier) N(0, (s·σ)²), s = outlier_scale
    quantized,        // N(0, σ²), then rounded to the digitizer grid: r·round(x / r)
  };
  Kind kind = Kind::gaussian;
  double sigma = 0.0;
  Eigen::Vector3d sigma_xyz = Eigen::Vector3d::Zero();
  double dof = 3.0;
  double outlier_fraction = 0.0;
  double outlier_scale = 1.0;
  double resolution = 0.0;  // grid step r > 0 (quantized only)

  static NoiseModel none() { return gaussian(0.0); }
  static NoiseModel gaussian(double sigma);
  static NoiseModel anisotropic(const Eigen::Vector3d& sigma_xyz);
  static NoiseModel uniform(double sigma);
  static NoiseModel student_t(double scale, double dof);
  static NoiseModel outlier_mixture(double sigma, double fraction, double scale);
  static NoiseModel quantized(double resolution, double sigma = 0.0);
};

std::string_view to_string(NoiseModel::Kind kind);

// Empty when the model is usable; otherwise why not (negative σ, ν ≤ 0, f ∉ [0, 1], s < 0,
// r ≤ 0 for quantized, non-finite values).
std::string_view validate(const NoiseModel& noise);

// Noisy copies of exact points (one point per column). `outlier` (size n) marks the points that
// drew the outlier component (all false for other kinds). Draw order: point by point, for each
// point the outlier decision first, then x, y(, z). An invalid model gives NaN points.
struct NoisyPoints2 {
  Eigen::Matrix2Xd points;
  Eigen::Array<bool, Eigen::Dynamic, 1> outlier;
};
struct NoisyPoints3 {
  Eigen::Matrix3Xd points;
  Eigen::Array<bool, Eigen::Dynamic, 1> outlier;
};
NoisyPoints2 add_noise(const Eigen::Matrix2Xd& exact, const NoiseModel& noise, Engine& engine);
NoisyPoints3 add_noise(const Eigen::Matrix3Xd& exact, const NoiseModel& noise, Engine& engine);

}  // namespace arcid::gen
