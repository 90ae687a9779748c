// libFuzzer target: every registered plane fitter, and every 3D circle method with the SVD
// plane, on the same decoded point set. Properties as for the 2D target, plus unit normals.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "arcid/fitters/registry.hpp"
#include "fuzz_input.hpp"

namespace {

// A unit normal is normalised in double precision; 1e-12 leaves room for the rounding of a
// 3-vector norm (~1e-16) after any final rotation a method applies.
bool is_unit(const Eigen::Vector3d& v) { return std::abs(v.norm() - 1.0) < 1e-12; }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using arcid::fuzz::require;
  const Eigen::Matrix3Xd points = arcid::fuzz::decode_points<3>(data, size);
  for (const arcid::PlaneMethod& method : arcid::plane_methods()) {
    const arcid::PlaneFit fit = method.fit(points);
    if (fit.summary.ok()) require(is_unit(fit.plane.normal) && std::isfinite(fit.plane.offset));
    if (points.cols() < method.min_points) require(!fit.summary.ok());
  }
  const arcid::PlaneMethod& svd = *arcid::find_plane_method("svd");
  for (const arcid::Circle3Method& method : arcid::circle3_methods()) {
    const arcid::Circle3Fit fit = method.fit(points, svd.fit);
    const arcid::Circle3& c = fit.circle;
    if (fit.summary.ok()) {
      require(c.center.allFinite() && is_unit(c.normal) && std::isfinite(c.radius) &&
              c.radius > 0.0);
    }
    if (!fit.summary.output_written) require(std::isnan(c.radius));
    if (points.cols() < method.min_points) require(!fit.summary.ok());
  }
  return 0;
}
