#include "arcid/generators/ankle_protocol.hpp"
#include "arcid/core/units.hpp"

#include <cmath>
#include <numbers>

namespace arcid::gen {
namespace {

// One arc of the marker: `pose(t_deg)` gives the joint angles at the k-th angle of the range.
template <typename Pose>
Arc3Trial marker_arc(const AnkleModel& model, const Axis3& axis, Interval range, int count,
                     Spacing spacing, const NoiseModel& noise, Engine& engine, Pose pose) {
  Arc3Trial arc;
  const Eigen::VectorXd deg = arc_angles(range.lo, range.hi - range.lo, count, spacing, engine);
  arc.true_angles = deg * kRadiansPerDegree;
  arc.true_points.resize(3, deg.size());
  for (Eigen::Index k = 0; k < deg.size(); ++k) arc.true_points.col(k) = model.marker(pose(deg(k)));
  const Eigen::Vector3d u = axis.direction.normalized();
  const Eigen::Vector3d p = arc.true_points.col(0);
  const Eigen::Vector3d center = axis.point + u * u.dot(p - axis.point);
  arc.truth = Circle3{center, u, (p - center).norm()};
  arc.true_axis = Axis3{center, u};
  NoisyPoints3 noisy = add_noise(arc.true_points, noise, engine);
  arc.points = std::move(noisy.points);
  arc.outlier = std::move(noisy.outlier);
  return arc;
}

}  // namespace

AnkleProtocolSpec AnkleProtocolSpec::experimental() {
  AnkleProtocolSpec spec;
  spec.dp_count = 13;
  spec.ie_count = 12;
  return spec;
}

std::string_view validate(const AnkleProtocolSpec& spec) {
  if (spec.dp_count < 1 || spec.ie_count < 1) return "each ankle arc needs at least 1 point";
  for (double v : {spec.dp_range.lo, spec.dp_range.hi, spec.ie_range.lo, spec.ie_range.hi,
                   spec.dp_arc_ie_deg, spec.ie_arc_dp_deg}) {
    if (!std::isfinite(v)) return "ankle protocol angles must be finite";
  }
  return {};
}

AnkleTrial make_ankle_trial(const AnkleModel& model, const AnkleProtocolSpec& spec,
                            const NoiseModel& noise, Engine& engine) {
  AnkleTrial trial;
  trial.true_uaj = model.uaj();
  trial.true_stj = model.stj(spec.ie_arc_dp_deg);
  trial.true_uaj_to_stj = model.uaj_to_stj(spec.ie_arc_dp_deg);
  trial.true_uaj_stj_angle_deg =
      angle_between_lines(trial.true_uaj.direction, trial.true_stj.direction) / kRadiansPerDegree;
  trial.true_marker_in_foot = model.marker_in_foot();
  trial.dp = marker_arc(model, trial.true_uaj, spec.dp_range, spec.dp_count, spec.spacing, noise,
                        engine, [&](double dp) {
                          return AnkleAngles{dp, spec.dp_arc_ie_deg};
                        });
  trial.ie = marker_arc(model, trial.true_stj, spec.ie_range, spec.ie_count, spec.spacing, noise,
                        engine, [&](double ie) {
                          return AnkleAngles{spec.ie_arc_dp_deg, ie};
                        });
  if (!validate(spec).empty()) {
    trial.dp.points.setConstant(kNaN);
    trial.ie.points.setConstant(kNaN);
  }
  return trial;
}

}  // namespace arcid::gen
