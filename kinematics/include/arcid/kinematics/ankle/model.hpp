// The 2-axis (2R) ankle model: a serial chain shank – talus – foot (dissertation section 2.1,
// after Dul & Johnson 1985). The talus turns relative to the shank about the upper ankle axis
// (UAJ, dorsiflexion/plantarflexion, θdp); the foot turns relative to the talus about the subtalar
// axis (STJ, inversion/eversion, θie), which the talus carries:
//   shank_T_foot(θdp, θie) = Rot(UAJ, θdp) · Rot(STJ at standing, θie) · shank_T_foot(0, 0).
//
// Units and conventions:
//  - lengths in millimetres; the angles of this header's API are in DEGREES where the seed uses
//    degrees (AnkleAngles, ranges, angles between axes); D-H rows, joint vectors and everything
//    from transform.hpp / dh_chain.hpp are in radians;
//  - shank frame = the dissertation's knee frame O_1 (docs/kinematics.md §1.2): origin between
//    the femoral epicondyles P1, P2 on the knee axis, x along the shank toward the foot (down), z
//    along the knee axis (medial for the right foot), y = z × x (posterior);
//  - foot frame: origin at P_f (the sole point under the ankle, on the positive x axis of the
//    shank frame at standing), axes parallel to the shank frame at standing; foot coordinates of
//    a landmark are its standing position minus P_f;
//  - angles are measured from standing (θdp = θie = 0): +θdp dorsiflexion, −θdp plantarflexion,
//    +θie eversion, −θie inversion (the seed's signs); each is a right-hand rotation about the
//    axis' stored direction;
//  - right foot by default; the left foot is its mirror image in the shank's sagittal plane
//    (z → −z; seed, after Dul & Johnson), with the same anatomical signs.
#pragma once

#include <Eigen/Core>
#include <array>

#include "arcid/core/lines.hpp"
#include "arcid/core/types.hpp"
#include "arcid/kinematics/dh_chain.hpp"
#include "arcid/kinematics/rotation.hpp"
#include "arcid/kinematics/transform.hpp"

namespace arcid {

enum class FootSide { right, left };

// θdp and θie in degrees, from standing.
struct AnkleAngles {
  double dp_deg = 0.0;
  double ie_deg = 0.0;
};

// Geometry of a RIGHT foot at standing, in the shank frame (mm). `side` mirrors it.
struct AnkleParameters {
  Eigen::Vector3d uaj_direction{kNaN, kNaN, kNaN};      // unit; +θdp = dorsiflexion
  Eigen::Vector3d stj_direction{kNaN, kNaN, kNaN};      // unit; +θie = eversion
  Eigen::Vector3d uaj_point_from_pf{kNaN, kNaN, kNaN};  // a point of the UAJ, minus P_f
  Eigen::Vector3d stj_point_from_pf{kNaN, kNaN, kNaN};  // a point of the STJ, minus P_f
  // [ASSUMP] P_f = (L, 0, 0): the seed puts P_f on the shank frame's x axis at the distance of
  // P6 but gives no number. L moves the knee row and d of the UAJ row only.
  double shank_length = 450.0;
  // [ASSUMP] P8 (the identification marker) in foot coordinates: a forefoot point 140 mm ahead
  // of P_f along the foot's long axis (anterior = −y at standing) at sole level
  // (docs/kinematics.md §4.1; the dissertation does not define P8).
  Eigen::Vector3d marker_from_pf{0.0, -140.0, 0.0};
  Interval dp_range{-40.0, 30.0};  // [SEED] common range of θdp, degrees
  Interval ie_range{-20.0, 20.0};  // [SEED] common range of θie, degrees
  FootSide side = FootSide::right;

  // The Dul & Johnson-derived instance of docs/kinematics.md §1.2-1.3: axis directions recovered
  // from the dissertation's Table 2 (ZYX fit, rms 0.003°) and axis positions fitted to Table 1
  // (rms 0.75 mm).
  static AnkleParameters dul_johnson();
};

// Reflection in the shank's sagittal plane (z → −z): maps right-foot points to left-foot points.
Eigen::Matrix3d sagittal_mirror();

class AnkleModel {
 public:
  explicit AnkleModel(const AnkleParameters& parameters = AnkleParameters::dul_johnson());

  const AnkleParameters& parameters() const { return parameters_; }
  FootSide side() const { return parameters_.side; }

  // Foot frame in the shank frame.
  Transform3 shank_T_foot(const AnkleAngles& angles) const;
  // Talus frame (the D-H frame whose z is the STJ) in the shank frame; depends on θdp only.
  Transform3 shank_T_talus(double dp_deg) const;

  // Landmarks in the shank frame.
  Eigen::Vector3d p_f(const AnkleAngles& angles) const;
  Eigen::Vector3d marker(const AnkleAngles& angles) const;  // P8
  // Landmarks in the foot frame (mirrored for the left foot).
  Eigen::Vector3d p_f_in_foot() const { return Eigen::Vector3d::Zero(); }
  Eigen::Vector3d marker_in_foot() const;

  // Joint axes in the shank frame: the UAJ is fixed; the STJ moves with θdp.
  Axis3 uaj() const;
  Axis3 stj(double dp_deg) const;

  // The D-H chain shank → foot (standard convention): row 0 the fixed knee row, row 1 the UAJ
  // (θ = θ2° + θdp), row 2 the STJ (θ = θ3° + θie), tool = foot frame. q = (θdp, θie) in radians.
  // standard_to_modified(dh_chain()) is the same chain in the modified convention.
  const DhChain& dh_chain() const { return chain_; }
  // The UAJ → STJ row with the UAJ at θdp: the ground truth an identification of both axes
  // should recover (a, α; d and θ depend on the chosen frames).
  DhParameters uaj_to_stj(double dp_deg) const;

  // Angles between the lines (acute, degrees): the seed's 38.23° and 60.21°.
  double knee_uaj_angle_deg() const;
  double uaj_stj_angle_deg() const;

  // Orientation of the foot frame relative to the shank frame, R = Rz(yaw)·Ry(pitch)·Rx(roll)
  // (identity at standing), in degrees: the seed's Table 2 angles (knee-frame labels).
  RollPitchYaw foot_rpy_deg(const AnkleAngles& angles) const;

 private:
  AnkleParameters parameters_;
  DhChain chain_;
};

}  // namespace arcid
