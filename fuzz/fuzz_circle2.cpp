// libFuzzer target: every registered 2D circle fitter on the same decoded point set.
// Properties: no crash, no sanitizer report, bounded time (libFuzzer's -timeout), and a status
// that is honest: ok means a finite centre and a finite positive radius; no output written
// means the outputs are NaN.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "arcid/fitters/registry.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using arcid::fuzz::require;
  const Eigen::Matrix2Xd points = arcid::fuzz::decode_points<2>(data, size);
  for (const arcid::Circle2Method& method : arcid::circle2_methods()) {
    const arcid::Circle2Fit fit = method.fit(points);
    const arcid::Circle2& c = fit.circle;
    if (fit.summary.ok()) {
      require(c.center.allFinite() && std::isfinite(c.radius) && c.radius > 0.0);
    }
    if (!fit.summary.output_written) require(std::isnan(c.radius));
    if (points.cols() < method.min_points) require(!fit.summary.ok());
  }
  return 0;
}
