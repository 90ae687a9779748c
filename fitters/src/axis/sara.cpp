#include "arcid/fitters/axis/sara.hpp"

#include "axis_data.hpp"
#include "symmetric_axis.hpp"

namespace arcid {

AxisFit fit_axis_sara(const AxisInput& input) {
  detail::AxisData data;
  if (const FitSummary s = detail::prepare_axis_data(input, {3, true}, data); !s.ok()) {
    return detail::failed_axis(data, s);
  }
  std::vector<detail::SegmentPair> frames;
  for (int k = 0; k < data.kept(); ++k) frames.push_back({data.proximal[k], data.distal[k]});
  const detail::SymmetricAxis sol = detail::solve_symmetric_axis(frames);
  if (!sol.summary.ok()) return detail::failed_axis(data, sol.summary);
  return detail::finish_axis(data, sol.first, sol.summary, {{"hinge_index", sol.hinge_index}});
}

}  // namespace arcid
