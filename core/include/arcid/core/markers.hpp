// Marker trajectories: the positions of M named markers of one segment over N frames, in the lab
// (measurement) frame and in the unit of the source (typically mm).
//
// A marker that was not seen in a frame has all three coordinates NaN ("missing"). Any other
// non-finite coordinate (Inf, or a NaN beside finite coordinates) is invalid input, which the
// axis methods report as non_finite_input.
#pragma once

#include <Eigen/Core>
#include <span>
#include <string>
#include <vector>

namespace arcid {

struct MarkerTrajectories {
  std::vector<std::string> names;  // M names, in the order of the columns of a frame
  // 3 × (N·M), frame-major: column f·M + m is marker m at frame f.
  Eigen::Matrix3Xd positions;
  std::string units;  // as declared by the source ("mm", "m"), empty when unknown

  [[nodiscard]] int markers() const { return static_cast<int>(names.size()); }
  [[nodiscard]] int frames() const {
    return names.empty() ? 0 : static_cast<int>(positions.cols()) / markers();
  }
  // The 3 × M positions of frame f.
  [[nodiscard]] auto frame(int f) const { return positions.middleCols(f * markers(), markers()); }
  [[nodiscard]] Eigen::Vector3d at(int f, int m) const { return positions.col(f * markers() + m); }
  [[nodiscard]] bool missing(int f, int m) const {
    return positions.col(f * markers() + m).array().isNaN().all();
  }
};

// The trajectories from separate frames (each 3 × M, in `names` order).
MarkerTrajectories make_marker_trajectories(std::vector<std::string> names,
                                            std::span<const Eigen::Matrix3Xd> frames,
                                            std::string units = {});

// The given markers, in the given order. Throws std::invalid_argument naming an unknown marker.
MarkerTrajectories select_markers(const MarkerTrajectories& all,
                                  std::span<const std::string> names);

}  // namespace arcid
