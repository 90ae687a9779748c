// The ankle identification protocol (dissertation section 4; docs/kinematics.md §4.1): the marker
// P8 is digitised while the foot turns about one axis at a time.
//  - DP arc: θdp over dp_range with the STJ held at θie = dp_arc_ie_deg (neutral): a circle
//    about the UAJ;
//  - IE arc: θie over ie_range with the UAJ held at θdp = ie_arc_dp_deg (neutral): a circle
//    about the STJ at that θdp.
// Simulated protocol [SEED]: 66 DP points over −40..30° (linspace(−40, 30, 66), an [ASSUMP], see
// docs/kinematics.md §4.1) and 41 IE points over −20..20° (1° steps). Experimental protocol [SEED]:
// 13 DP and 12 IE positions (MicroScribe, right foot of one subject), here evenly spaced over the
// same ranges [ASSUMP].
// Points are in the shank frame, millimetres; ranges and held angles in degrees (the seed's unit);
// Arc3Trial::true_angles in radians from standing. Noise: σ = 0.04 mm is the seed's value read
// in model units (the default); 0.4 mm is the digitizer-realistic case (docs/kinematics.md §4.2).
#pragma once

#include "arcid/core/lines.hpp"
#include "arcid/generators/arcs.hpp"
#include "arcid/generators/noise.hpp"
#include "arcid/kinematics/ankle/model.hpp"

namespace arcid::gen {

inline constexpr double kAnkleSigmaModelUnits = 0.04;  // mm, the seed's σ read literally
inline constexpr double kAnkleSigmaDigitizer = 0.4;    // mm, the seed's σ read as centimetres

struct AnkleProtocolSpec {
  int dp_count = 66;
  Interval dp_range{-40.0, 30.0};
  double dp_arc_ie_deg = 0.0;  // θie held during the DP arc
  int ie_count = 41;
  Interval ie_range{-20.0, 20.0};
  double ie_arc_dp_deg = 0.0;  // θdp held during the IE arc
  Spacing spacing = Spacing::uniform;

  static AnkleProtocolSpec simulated() { return {}; }
  static AnkleProtocolSpec experimental();
};

// Empty when usable; otherwise why not (counts < 1, non-finite angles).
std::string_view validate(const AnkleProtocolSpec& spec);

struct AnkleTrial {
  Arc3Trial dp;    // P8 about the UAJ
  Arc3Trial ie;    // P8 about the STJ
  Axis3 true_uaj;  // shank frame, direction as in the model (+θdp = dorsiflexion)
  Axis3 true_stj;  // shank frame, at θdp = ie_arc_dp_deg (+θie = eversion)
  // The standard D-H row UAJ → STJ of the model's chain at θdp = ie_arc_dp_deg: a (common normal
  // length, mm) and α (twist, rad) are what an identification can compare; θ and d depend on
  // the frames chosen on the axes.
  DhParameters true_uaj_to_stj;
  double true_uaj_stj_angle_deg = kNaN;  // angle between the axis lines, [0°, 90°]
  // Ground truth for the marker: P8 in foot coordinates.
  Eigen::Vector3d true_marker_in_foot{kNaN, kNaN, kNaN};
};

// Draw order: DP spacing (if random), DP noise, IE spacing, IE noise. The arcs' truth circles
// are computed from the model's axes and the exact marker positions.
AnkleTrial make_ankle_trial(const AnkleModel& model, const AnkleProtocolSpec& spec,
                            const NoiseModel& noise, Engine& engine);

}  // namespace arcid::gen
