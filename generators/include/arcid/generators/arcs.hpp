// Seeded arc scenarios with their ground truth: points on a circle in the plane, and a point
// rotated about an axis in space. Angles in radians; lengths in the unit of the spec. The data
// maker never sees a fitter (docs/conventions.md §7): experiments, benchmarks and tests join
// them.
#pragma once

#include <Eigen/Core>
#include <numbers>
#include <string_view>

#include "arcid/core/types.hpp"
#include "arcid/generators/engine.hpp"
#include "arcid/generators/noise.hpp"

namespace arcid::gen {

// How n angles are placed on [start, start + span] (endpoints included unless random):
enum class Spacing {
  uniform,         // start + span·k/(n−1)
  random,          // start + span·U_k, U_k ~ U[0, 1) drawn from the engine, sorted ascending
  clustered_ends,  // start + span·(1 − cos(πk/(n−1)))/2: dense at both ends (Chebyshev–Lobatto)
};

std::string_view to_string(Spacing spacing);

// The n angles of a spacing; draws from `engine` only for Spacing::random. n = 1 gives `start`.
Eigen::VectorXd arc_angles(double start, double span, int n, Spacing spacing, Engine& engine);

struct Arc2Spec {
  Circle2 circle{{0.0, 0.0}, 1.0};
  double start = 0.0;                  // angle of the first point from the +x axis
  double span = std::numbers::pi / 3;  // 60°, the seed's 2D test arc
  int n = 20;
  Spacing spacing = Spacing::uniform;
};

// A point rotated about an axis (right-hand rule about axis.direction): the k-th point is
// Rot(axis, start_angle + t_k)·point.
struct Arc3Spec {
  Axis3 axis{{0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}};
  Eigen::Vector3d point{1.0, 0.0, 0.0};
  double start_angle = 0.0;
  double span = std::numbers::pi / 3;
  int n = 20;
  Spacing spacing = Spacing::uniform;
};

// Empty when the spec is usable; otherwise why not (n < 1, non-finite values, zero radius, zero
// axis direction, a point on the axis).
std::string_view validate(const Arc2Spec& spec);
std::string_view validate(const Arc3Spec& spec);

struct Arc2Trial {
  Circle2 truth;
  Eigen::Matrix2Xd true_points;
  Eigen::Matrix2Xd points;      // true_points + noise
  Eigen::VectorXd true_angles;  // polar angle of each true point about truth.center (rad)
  Eigen::Array<bool, Eigen::Dynamic, 1> outlier;  // points that drew the outlier component
};

struct Arc3Trial {
  Circle3 truth;    // centre on the axis, normal = true_axis.direction
  Axis3 true_axis;  // point = truth.center, unit direction
  Eigen::Matrix3Xd true_points;
  Eigen::Matrix3Xd points;
  Eigen::VectorXd true_angles;  // rotation angle of each true point (rad): make_arc3_trial
                                // from spec.point; the ankle protocol from standing
  Eigen::Array<bool, Eigen::Dynamic, 1> outlier;
};

// Draw order: spacing (if random), then noise. An invalid spec or noise model gives a trial with
// NaN points (check validate() first).
Arc2Trial make_arc2_trial(const Arc2Spec& spec, const NoiseModel& noise, Engine& engine);
Arc3Trial make_arc3_trial(const Arc3Spec& spec, const NoiseModel& noise, Engine& engine);

}  // namespace arcid::gen
