#include "arcid/generators/ankle_session.hpp"
#include "arcid/core/units.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <boost/random/normal_distribution.hpp>
#include <boost/random/uniform_01.hpp>
#include <cmath>
#include <numbers>

#include "arcid/core/lines.hpp"
#include "arcid/kinematics/ankle/workspace.hpp"

namespace arcid::gen {
namespace {

// Stream ids: the subject stream is shared by every cell; the protocol stream is the cell's
// scenario id moved by a fixed odd offset so that it never equals a measurement stream.
constexpr std::uint64_t kSubjectStream = 0x5ab1ec7ull;
constexpr std::uint64_t kProtocolOffset = 0x9e3779b97f4a7c15ull;

bool finite_non_negative(double v) { return std::isfinite(v) && v >= 0.0; }

double standard_normal(Engine& engine) {
  return boost::random::normal_distribution<double>(0.0, 1.0)(engine);
}

Eigen::Vector3d random_unit_vector(Engine& engine) {
  Eigen::Vector3d v;
  do {
    v = Eigen::Vector3d(standard_normal(engine), standard_normal(engine), standard_normal(engine));
  } while (v.norm() < 1e-12);
  return v.normalized();
}

// Marker positions of a plate (3 × markers) in its segment's frame.
Eigen::Matrix3Xd plate(const Eigen::Vector3d& center, const Eigen::Vector3d& outward,
                       const ClusterSpec& spec) {
  const Eigen::Vector3d n = outward.normalized();
  const Eigen::Vector3d e1 = n.unitOrthogonal();
  const Eigen::Vector3d e2 = n.cross(e1);
  Eigen::Matrix3Xd m(3, spec.markers);
  for (int j = 0; j < spec.markers; ++j) {
    const double phi = 2.0 * std::numbers::pi * j / spec.markers;
    m.col(j) = center + 0.5 * spec.size_mm * (std::cos(phi) * e1 + std::sin(phi) * e2);
  }
  return m;
}

// Soft-tissue artefact of one marker over a motion (3 × poses, segment frame), its largest
// displacement scaled to `amplitude`. The random draws are made whatever the amplitude, so cells
// that differ only in amplitudes see the same artefact shapes.
Eigen::Matrix3Xd artefact(const Eigen::VectorXd& dp_deg, const Eigen::VectorXd& ie_deg,
                          double amplitude, Engine& engine) {
  const Eigen::Vector3d e1 = random_unit_vector(engine);
  const Eigen::Vector3d e2 = random_unit_vector(engine);
  const double phi1 = 2.0 * std::numbers::pi * boost::random::uniform_01<double>()(engine);
  const double phi2 = 2.0 * std::numbers::pi * boost::random::uniform_01<double>()(engine);
  Eigen::Matrix3Xd d(3, dp_deg.size());
  for (Eigen::Index k = 0; k < dp_deg.size(); ++k) {
    d.col(k) = e1 * std::sin(2.0 * std::numbers::pi * dp_deg(k) / 70.0 + phi1) +
               e2 * std::sin(2.0 * std::numbers::pi * ie_deg(k) / 40.0 + phi2);
  }
  const double peak = d.size() > 0 ? d.colwise().norm().maxCoeff() : 0.0;
  if (amplitude == 0.0 || peak == 0.0) return Eigen::Matrix3Xd::Zero(3, dp_deg.size());
  return d * (amplitude / peak);
}

// Pose-by-pose positions of a segment's plate markers: lab_T_segment(k) · (local + artefact).
std::vector<Eigen::Matrix3Xd> plate_trajectories(const Eigen::Matrix3Xd& local,
                                                 const std::vector<Transform3>& lab_T_segment,
                                                 const MotionRecording& rec, double sta_mm,
                                                 Engine& protocol) {
  std::vector<Eigen::Matrix3Xd> out;
  for (Eigen::Index m = 0; m < local.cols(); ++m) {
    const Eigen::Matrix3Xd sta = artefact(rec.dp_deg, rec.ie_deg, sta_mm, protocol);
    Eigen::Matrix3Xd x(3, rec.dp_deg.size());
    for (Eigen::Index k = 0; k < x.cols(); ++k) {
      x.col(k) = lab_T_segment[static_cast<std::size_t>(k)] * (local.col(m) + sta.col(k));
    }
    out.push_back(std::move(x));
  }
  return out;
}

std::vector<Eigen::Matrix3Xd> noisy(const std::vector<Eigen::Matrix3Xd>& exact,
                                    const NoiseModel& noise, Engine& engine) {
  std::vector<Eigen::Matrix3Xd> out;
  for (const auto& x : exact) out.push_back(add_noise(x, noise, engine).points);
  return out;
}

// The true state of one motion: joint angles, shank poses, the digitized landmark and both
// plates. Protocol draw order: shank axis and direction, the re-placement offsets, the foot
// plate's artefacts, the shank plate's artefacts.
MotionRecording record_motion(const AnkleModel& model, Eigen::VectorXd dp_deg,
                              Eigen::VectorXd ie_deg, const ClusterSpec& clusters,
                              const ProtocolErrors& errors, Engine& protocol) {
  MotionRecording rec;
  rec.dp_deg = std::move(dp_deg);
  rec.ie_deg = std::move(ie_deg);
  const Eigen::Index n = rec.dp_deg.size();
  const Axis3 pivot{model.uaj().point, random_unit_vector(protocol)};
  const Eigen::Vector3d shift = random_unit_vector(protocol);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double s = n > 1 ? std::sin(std::numbers::pi * static_cast<double>(k) / (n - 1)) : 0.0;
    Transform3 lab_T_shank =
        rotation_about_line(pivot, errors.shank_rotation_deg * s * kRadiansPerDegree);
    lab_T_shank.pretranslate(errors.shank_translation_mm * s * shift);
    rec.lab_T_shank.push_back(lab_T_shank);
  }
  std::vector<Transform3> lab_T_foot;
  rec.true_digitizer.resize(3, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const Transform3 shank_T_foot = model.shank_T_foot({rec.dp_deg(k), rec.ie_deg(k)});
    Eigen::Vector3d offset;
    for (int i = 0; i < 3; ++i) {
      offset(i) = errors.digitizer_replacement_mm * standard_normal(protocol);
    }
    const auto& lab_T_shank = rec.lab_T_shank[static_cast<std::size_t>(k)];
    rec.true_digitizer.col(k) = lab_T_shank * (shank_T_foot * (model.marker_in_foot() + offset));
    lab_T_foot.push_back(lab_T_shank * shank_T_foot);
  }
  const Eigen::Vector3d foot_center =
      model.side() == FootSide::left ? Eigen::Vector3d(sagittal_mirror() * clusters.foot_center)
                                     : clusters.foot_center;
  const Eigen::Matrix3Xd foot_plate = plate(foot_center, Eigen::Vector3d(-1.0, 0.0, 0.0), clusters);
  const Eigen::Matrix3Xd shank_plate =
      plate(clusters.shank_center, Eigen::Vector3d(0.0, -1.0, 0.0), clusters);
  rec.true_foot_markers = plate_trajectories(foot_plate, lab_T_foot, rec, errors.sta_mm, protocol);
  rec.true_shank_markers =
      plate_trajectories(shank_plate, rec.lab_T_shank, rec, errors.sta_mm, protocol);
  return rec;
}

// The held joint's angle at pose k of n (leakage); draws one uniform per pose whatever the kind.
Eigen::VectorXd held_angles(double held, Eigen::Index n, const ProtocolErrors& errors,
                            Engine& protocol) {
  Eigen::VectorXd out(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double u = boost::random::uniform_01<double>()(protocol);
    const double drift = n > 1 ? static_cast<double>(k) / (n - 1) : 0.0;
    out(k) = held + errors.leakage_deg *
                        (errors.leakage == ProtocolErrors::Leakage::drift ? drift : 2.0 * u - 1.0);
  }
  return out;
}

// The digitized arc in the ideal protocol's form (see marker_arc in ankle_protocol.cpp).
Arc3Trial digitizer_arc(const MotionRecording& rec, const Axis3& axis,
                        const Eigen::VectorXd& sweep_deg) {
  Arc3Trial arc;
  arc.true_angles = sweep_deg * kRadiansPerDegree;
  arc.true_points = rec.true_digitizer;
  arc.points = rec.digitizer;
  arc.outlier = Eigen::Array<bool, Eigen::Dynamic, 1>::Constant(rec.digitizer.cols(), false);
  const Eigen::Vector3d u = axis.direction.normalized();
  const Eigen::Vector3d p = arc.true_points.col(0);
  const Eigen::Vector3d center = axis.point + u * u.dot(p - axis.point);
  arc.truth = Circle3{center, u, (p - center).norm()};
  arc.true_axis = Axis3{center, u};
  return arc;
}

void poison(MotionRecording& rec) {
  rec.digitizer.setConstant(kNaN);
  for (auto& m : rec.foot_markers) m.setConstant(kNaN);
  for (auto& m : rec.shank_markers) m.setConstant(kNaN);
}

}  // namespace

std::string_view validate(const SubjectSpec& spec) {
  if (!finite_non_negative(spec.axis_sd) || !finite_non_negative(spec.foot_scale_sd)) {
    return "subject spreads must be finite and >= 0";
  }
  return {};
}

std::string_view validate(const ClusterSpec& spec) {
  if (spec.markers < 1 || spec.markers > 16) return "a marker plate has 1 to 16 markers";
  if (!std::isfinite(spec.size_mm) || !(spec.size_mm > 0.0)) {
    return "the plate size must be finite and > 0";
  }
  if (!spec.foot_center.allFinite() || !spec.shank_center.allFinite()) {
    return "plate centres must be finite";
  }
  return {};
}

std::string_view validate(const SessionMotion& m) {
  if (m.dp_poses < 1 || m.ie_poses < 1 || m.combined_poses < 1) {
    return "every motion needs at least 1 pose";
  }
  for (double rom : {m.dp_rom_deg, m.ie_rom_deg}) {
    if (!std::isfinite(rom) || !(rom > 0.0) || rom > 180.0) {
      return "ranges of motion must be in (0, 180] degrees";
    }
  }
  if (!std::isfinite(m.dp_arc_ie_deg) || !std::isfinite(m.ie_arc_dp_deg) ||
      !std::isfinite(m.combined_cycles) || !(m.combined_cycles > 0.0)) {
    return "held angles must be finite and the circumduction cycles > 0";
  }
  return {};
}

std::string_view validate(const ProtocolErrors& e) {
  for (double v : {e.leakage_deg, e.shank_rotation_deg, e.shank_translation_mm, e.sta_mm,
                   e.digitizer_replacement_mm}) {
    if (!finite_non_negative(v)) return "protocol error amplitudes must be finite and >= 0";
  }
  return validate(e.noise);
}

AnkleParameters draw_subject(const AnkleParameters& nominal, const SubjectSpec& spec,
                             Engine& engine) {
  AnkleParameters p = nominal;
  if (spec.axis_sd > 0.0) {
    const AnkleUncertainty sd = AnkleUncertainty::isman_inman(spec.axis_sd);
    std::array<double, 4> offsets{};
    const std::array<double, 4> sds{sd.uaj_tilt, sd.uaj_rotation, sd.stj_elevation,
                                    sd.stj_deviation};
    for (std::size_t i = 0; i < 4; ++i) offsets[i] = sds[i] * standard_normal(engine);
    p = perturb_axes(nominal, offsets);
  }
  if (spec.foot_scale_sd > 0.0) {
    const double s = std::clamp(1.0 + spec.foot_scale_sd * standard_normal(engine), 0.7, 1.3);
    p.uaj_point_from_pf *= s;
    p.stj_point_from_pf *= s;
    p.marker_from_pf *= s;
  }
  return p;
}

SessionEngines session_engines(std::uint64_t master_seed, std::uint64_t scenario_id,
                               std::uint64_t trial) {
  return SessionEngines{trial_engine(master_seed, kSubjectStream, trial),
                        trial_engine(master_seed, scenario_id + kProtocolOffset, trial),
                        trial_engine(master_seed, scenario_id, trial)};
}

AnkleSession make_ankle_session(const AnkleParameters& nominal, const SubjectSpec& subject,
                                const ClusterSpec& clusters, const SessionMotion& motion,
                                const ProtocolErrors& errors, SessionEngines& engines) {
  const bool valid = validate(subject).empty() && validate(clusters).empty() &&
                     validate(motion).empty() && validate(errors).empty();
  AnkleSession s;
  s.subject = valid ? draw_subject(nominal, subject, engines.subject) : nominal;
  const AnkleModel model(s.subject);
  const AnkleParameters& p = s.subject;
  s.true_uaj = model.uaj();
  s.true_stj = model.stj(motion.ie_arc_dp_deg);
  s.true_uaj_to_stj = model.uaj_to_stj(motion.ie_arc_dp_deg);
  s.true_uaj_stj_angle_deg =
      angle_between_lines(s.true_uaj.direction, s.true_stj.direction) / kRadiansPerDegree;
  const double dp_mid = 0.5 * (p.dp_range.lo + p.dp_range.hi);
  const double ie_mid = 0.5 * (p.ie_range.lo + p.ie_range.hi);
  Engine& measurement = engines.measurement;
  Engine& protocol = engines.protocol;
  const int n_dp = std::max(motion.dp_poses, 1);
  const int n_ie = std::max(motion.ie_poses, 1);
  const int n_comb = std::max(motion.combined_poses, 1);

  // The ideal protocol's measurement draw order first: DP spacing, DP digitizer noise, IE
  // spacing, IE digitizer noise.
  const Eigen::VectorXd dp_sweep = arc_angles(dp_mid - 0.5 * motion.dp_rom_deg, motion.dp_rom_deg,
                                              n_dp, motion.spacing, measurement);
  s.dp = record_motion(model, dp_sweep, held_angles(motion.dp_arc_ie_deg, n_dp, errors, protocol),
                       clusters, errors, protocol);
  s.dp.digitizer = add_noise(s.dp.true_digitizer, errors.noise, measurement).points;
  const Eigen::VectorXd ie_sweep = arc_angles(ie_mid - 0.5 * motion.ie_rom_deg, motion.ie_rom_deg,
                                              n_ie, motion.spacing, measurement);
  s.ie = record_motion(model, held_angles(motion.ie_arc_dp_deg, n_ie, errors, protocol), ie_sweep,
                       clusters, errors, protocol);
  s.ie.digitizer = add_noise(s.ie.true_digitizer, errors.noise, measurement).points;
  for (MotionRecording* rec : {&s.dp, &s.ie}) {
    rec->foot_markers = noisy(rec->true_foot_markers, errors.noise, measurement);
    rec->shank_markers = noisy(rec->true_shank_markers, errors.noise, measurement);
  }

  Eigen::VectorXd dp_comb(n_comb), ie_comb(n_comb);
  for (int k = 0; k < n_comb; ++k) {
    const double phase = 2.0 * std::numbers::pi * motion.combined_cycles * k / n_comb;
    dp_comb(k) = dp_mid + 0.5 * motion.dp_rom_deg * std::cos(phase);
    ie_comb(k) = ie_mid + 0.5 * motion.ie_rom_deg * std::sin(phase);
  }
  s.combined = record_motion(model, dp_comb, ie_comb, clusters, errors, protocol);
  s.combined.digitizer = add_noise(s.combined.true_digitizer, errors.noise, measurement).points;
  s.combined.foot_markers = noisy(s.combined.true_foot_markers, errors.noise, measurement);
  s.combined.shank_markers = noisy(s.combined.true_shank_markers, errors.noise, measurement);

  if (!valid) {
    for (MotionRecording* rec : {&s.dp, &s.ie, &s.combined}) poison(*rec);
  }
  s.dp_arc = digitizer_arc(s.dp, s.true_uaj, dp_sweep);
  s.ie_arc = digitizer_arc(s.ie, s.true_stj, ie_sweep);
  return s;
}

}  // namespace arcid::gen
