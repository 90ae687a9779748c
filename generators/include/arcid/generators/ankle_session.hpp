// A realistic ankle-axis identification session: one simulated subject, marker clusters on the
// shank and the foot, the digitized point of the arc protocol, and the errors of a real
// measurement — leakage of the held joint, shank motion, soft-tissue artefact on skin markers,
// digitizer re-placement and measurement noise. With every error at zero, the subject at the
// model's geometry and the seed's arc ranges and counts, the digitized arcs are bit-for-bit those
// of make_ankle_trial (ankle_protocol.hpp) drawn with the same measurement engine.
//
// Units and frames: millimetres and degrees (the ankle model's units); every point is in the lab
// frame, which is the shank frame at the first pose of each motion (the shank motion is zero
// there), so the true axes below are where every method reports its axis.
//
// Randomness comes from three independent streams (session_engines): the subject (shared by
// every cell of a study for the same trial index, so cells compare the same subjects), the
// protocol errors, and the measurement noise. Nothing depends on thread or rank count.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "arcid/core/types.hpp"
#include "arcid/generators/ankle_protocol.hpp"
#include "arcid/generators/engine.hpp"
#include "arcid/generators/noise.hpp"
#include "arcid/kinematics/ankle/model.hpp"
#include "arcid/kinematics/transform.hpp"

namespace arcid::gen {

// A population of ankles about the model's geometry.
struct SubjectSpec {
  // Multiples of Isman & Inman's (1969) standard deviations on the four axis angles of
  // AnkleUncertainty (UAJ tilt 4°, rotation 7°; STJ elevation 9°, deviation 11°), each drawn
  // N(0, (k·SD)²) and applied by perturb_axes. 0 keeps the model's axes exactly.
  double axis_sd = 1.0;
  // Relative standard deviation of the foot's size: the axis points and every foot landmark
  // (measured from P_f) scale by s ~ N(1, sd²), clamped to [0.7, 1.3]. 0 keeps the size.
  double foot_scale_sd = 0.05;
};

// Empty when usable; otherwise why not (negative or non-finite spreads).
std::string_view validate(const SubjectSpec& spec);

// Draw order: the four axis angles, then the scale. Draws nothing for a zero spread.
AnkleParameters draw_subject(const AnkleParameters& nominal, const SubjectSpec& spec,
                             Engine& engine);

// Rigid marker plates: `markers` markers evenly on a circle of diameter `size_mm` about the plate
// centre, in the plane normal to the plate's outward direction.
struct ClusterSpec {
  int markers = 4;        // 3 or 4 per segment (≥ 3 non-collinear for pose-based methods)
  double size_mm = 60.0;  // plate diameter
  // Foot plate on the dorsum of the midfoot, in foot coordinates (from P_f; x down, y posterior,
  // z medial at standing): 50 mm above the sole, 80 mm anterior of P_f; outward = up (−x).
  Eigen::Vector3d foot_center{-50.0, -80.0, 0.0};
  // Shank plate on the anterior tibia, in the shank frame: 250 mm below the knee frame's origin,
  // 45 mm anterior; outward = anterior (−y).
  Eigen::Vector3d shank_center{250.0, -45.0, 0.0};
};

std::string_view validate(const ClusterSpec& spec);

// The two isolated arcs of the seed's protocol and a combined circumduction.
struct SessionMotion {
  // DP arc: θdp over rom centred in the subject's DP range, θie held at dp_arc_ie_deg.
  double dp_rom_deg = 70.0;
  int dp_poses = 20;
  double dp_arc_ie_deg = 0.0;
  // IE arc: θie over rom centred in the subject's IE range, θdp held at ie_arc_dp_deg.
  double ie_rom_deg = 40.0;
  int ie_poses = 20;
  double ie_arc_dp_deg = 0.0;
  Spacing spacing = Spacing::uniform;
  // Combined motion for the two-axis fit: pose k of n at t = k/n,
  //   θdp = c_dp + dp_rom/2·cos(2π·cycles·t),  θie = c_ie + ie_rom/2·sin(2π·cycles·t).
  int combined_poses = 40;
  double combined_cycles = 1.0;
};

std::string_view validate(const SessionMotion& motion);

struct ProtocolErrors {
  // The held joint moves by up to `leakage_deg`: as a drift (linear from 0 at the first pose to
  // leakage_deg at the last) or at random per pose (uniform on ±leakage_deg).
  enum class Leakage { drift, random };
  double leakage_deg = 0.0;
  Leakage leakage = Leakage::drift;
  // Shank motion: the shank turns by shank_rotation_deg·s_k about a random axis through the UAJ
  // point and shifts by shank_translation_mm·s_k along a random direction, s_k = sin(π k/(n−1))
  // (zero at the first and last pose, peak mid-motion), a random axis and direction per motion.
  double shank_rotation_deg = 0.0;
  double shank_translation_mm = 0.0;
  // Soft-tissue artefact on the cluster markers (skin-mounted; the digitized point is on bone):
  // marker m moves in its segment by a(e1 sin(2π θdp/70° + φ1) + e2 sin(2π θie/40° + φ2)), with
  // random unit e1, e2 and phases per marker and motion, scaled so that the largest displacement
  // over the motion's poses is exactly sta_mm: smooth and correlated with the joint angles.
  double sta_mm = 0.0;
  // The digitizer stylus is re-placed on the landmark at every pose with this standard deviation
  // per coordinate (foot frame).
  double digitizer_replacement_mm = 0.0;
  // Measurement noise on every measured point (digitizer and markers).
  NoiseModel noise = NoiseModel::gaussian(kAnkleSigmaDigitizer);
};

std::string_view validate(const ProtocolErrors& errors);

struct SessionEngines {
  Engine subject;
  Engine protocol;
  Engine measurement;
};

// The three streams of one trial: measurement = trial_engine(master, scenario_id, trial), the
// engine an ideal-protocol study hands to make_ankle_trial; protocol = the same with a fixed
// offset on the scenario id; subject = trial_engine(master, a fixed subject stream id, trial),
// independent of the cell.
SessionEngines session_engines(std::uint64_t master_seed, std::uint64_t scenario_id,
                               std::uint64_t trial);

// One motion as it was measured. Marker matrices are 3 × poses, one per marker, lab frame.
struct MotionRecording {
  Eigen::VectorXd dp_deg, ie_deg;       // true joint angles per pose
  std::vector<Transform3> lab_T_shank;  // true shank pose per pose (identity at pose 0)
  Eigen::Matrix3Xd true_digitizer, digitizer;
  std::vector<Eigen::Matrix3Xd> true_foot_markers, foot_markers;
  std::vector<Eigen::Matrix3Xd> true_shank_markers, shank_markers;
};

struct AnkleSession {
  AnkleParameters subject;
  MotionRecording dp, ie, combined;
  // The digitized arcs in the ideal protocol's form (points = the recordings' digitizer points;
  // truth circle from the true axis and the first true point, as make_ankle_trial).
  Arc3Trial dp_arc, ie_arc;
  Axis3 true_uaj;  // lab frame
  Axis3 true_stj;  // lab frame, at θdp = ie_arc_dp_deg
  DhParameters true_uaj_to_stj;
  double true_uaj_stj_angle_deg = kNaN;
};

// Draws one session. Measurement draw order: DP spacing (if random), DP digitizer noise, IE
// spacing, IE digitizer noise (the ideal protocol's order), then DP, IE foot and shank marker
// noise, then the combined motion's digitizer and marker noise. An invalid spec gives NaN points.
AnkleSession make_ankle_session(const AnkleParameters& nominal, const SubjectSpec& subject,
                                const ClusterSpec& clusters, const SessionMotion& motion,
                                const ProtocolErrors& errors, SessionEngines& engines);

}  // namespace arcid::gen
