// Marker-trajectory scenes for the joint-axis methods: a distal cluster turning about a known
// axis (or a 2R chain: proximal joint, then distal joint) relative to a proximal cluster that may
// move rigidly in the lab. Lengths in mm, angles in radians. Exact (noise-free) positions; add
// noise with noise.hpp.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <string>
#include <vector>

#include "arcid/core/markers.hpp"
#include "arcid/core/types.hpp"

namespace arcid::gen {

struct HingeScene {
  Axis3 axis;                       // proximal joint, in the proximal segment's frame
  Axis3 second;                     // 2R scenes: the distal joint's axis at zero angles
  Eigen::Matrix3Xd distal_shape;    // distal markers at zero angles, proximal frame
  Eigen::Matrix3Xd proximal_shape;  // proximal markers, proximal frame
  // Lab pose of the proximal frame at frame k (default identity: a static proximal segment).
  std::function<Eigen::Isometry3d(int)> proximal_pose = [](int) {
    return Eigen::Isometry3d::Identity();
  };
};

// The rigid motion rotating by `angle` (right-handed) about the line.
Eigen::Isometry3d rotation_about(const Axis3& line, double angle);

// Distal markers (named D0, D1, ...) at angles[k] = (θ1, θ2); θ2 is used only with two_axes,
// as Rot(axis, θ1)·Rot(second, θ2).
MarkerTrajectories distal_trajectories(const HingeScene& scene,
                                       const std::vector<Eigen::Vector2d>& angles,
                                       bool two_axes = false);
// Proximal markers (P0, P1, ...) over `frames` frames.
MarkerTrajectories proximal_trajectories(const HingeScene& scene, int frames);

// n angles evenly over [from, to], θ2 = 0.
std::vector<Eigen::Vector2d> arc_angles(double from, double to, int n);

// An ankle-like scene: a generic axis ~300 mm from the origin, a 4-marker distal cluster of
// ~40 mm about 90 mm from it, a 4-marker proximal cluster, a second axis skew to the first.
HingeScene ankle_scene();

// Makes the proximal segment move: up to ~8° of rotation and ~10 mm of translation.
void move_proximal(HingeScene& scene);

// A line of the scene's proximal frame in the lab frame of frame 0.
Axis3 lab_axis(const HingeScene& scene, const Axis3& line);

}  // namespace arcid::gen
