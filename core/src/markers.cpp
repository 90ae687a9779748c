#include "arcid/core/markers.hpp"

#include <algorithm>
#include <stdexcept>

namespace arcid {

MarkerTrajectories make_marker_trajectories(std::vector<std::string> names,
                                            std::span<const Eigen::Matrix3Xd> frames,
                                            std::string units) {
  MarkerTrajectories t;
  const auto m = static_cast<Eigen::Index>(names.size());
  t.names = std::move(names);
  t.units = std::move(units);
  t.positions.resize(3, m * static_cast<Eigen::Index>(frames.size()));
  for (std::size_t f = 0; f < frames.size(); ++f) {
    if (frames[f].cols() != m) throw std::invalid_argument("a frame has the wrong marker count");
    t.positions.middleCols(static_cast<Eigen::Index>(f) * m, m) = frames[f];
  }
  return t;
}

MarkerTrajectories select_markers(const MarkerTrajectories& all,
                                  std::span<const std::string> names) {
  std::vector<int> index;
  for (const auto& name : names) {
    const auto it = std::find(all.names.begin(), all.names.end(), name);
    if (it == all.names.end()) throw std::invalid_argument("unknown marker '" + name + "'");
    index.push_back(static_cast<int>(it - all.names.begin()));
  }
  MarkerTrajectories out;
  out.names.assign(names.begin(), names.end());
  out.units = all.units;
  const int m = static_cast<int>(index.size());
  out.positions.resize(3, static_cast<Eigen::Index>(all.frames()) * m);
  for (int f = 0; f < all.frames(); ++f) {
    for (int k = 0; k < m; ++k) out.positions.col(f * m + k) = all.at(f, index[k]);
  }
  return out;
}

}  // namespace arcid
