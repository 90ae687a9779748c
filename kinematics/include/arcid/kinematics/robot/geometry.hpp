// Geometry of the hybrid serial-parallel 2-DOF ankle rehabilitation robot (dissertation §3,
// Fig. 4; docs/kinematics.md §2.1-2.2).
//
// Frames and units. Lengths in metres, angles in radians unless a name says `_deg`.
//   Base frame O_b [A: at the centre of the 0.60 × 0.40 m base plate]: x_b forward (toes),
//   y_b left (= medial of the right foot), z_b up. Platform frame O_p: parallel to O_b at the
//   neutral (standing) pose [S], origin on the platform plane directly under the ankle.
// Joints. Two prismatic legs, U-joints at B_i on the base, S-joints at A_i on the platform [S].
// The passive serial chain: R1 along the upper ankle joint (UAJ), C1 along the subtalar joint
// (STJ) whose slide is locked at the patient setting (so the mechanism has 2 DOF,
// docs/kinematics.md §2.2). Signs (dissertation §2.1): +θ_dp = dorsiflexion (toes up), +θ_ie =
// eversion.
//
// Tags: [S] the dissertation's number, [A] an assumption (docs/kinematics.md §5), each a named
// field here.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string_view>

#include "arcid/core/types.hpp"

namespace arcid {

// The three readings of the seed's "angle of 23° with the x_p z_p plane and 41° with the
// x_p y_p plane" for the STJ direction u_s (docs/kinematics.md §2.1). None of the seed's robot
// numbers can tell them apart.
enum class StjReading {
  literal,      // L: true line-plane angles: u_y = sin 23°, u_z = sin 41°
  elevation,    // S: 41° true elevation, 23° azimuth of the horizontal projection (Turmell-Meter)
  projections,  // P: both angles are projections (Isman-Inman): u ∝ (1, tan 23°, tan 41°)
};

std::string_view to_string(StjReading reading);
// Accepts "L"/"S"/"P" or the enumerator names; nullopt otherwise.
std::optional<StjReading> stj_reading_from_string(std::string_view text);

// Unit STJ direction u_s (anterior-medial-superior, base/platform frame at neutral) for the angle
// `deg_xz` between the axis and the x_p z_p plane and `deg_xy` between the axis and the x_p y_p
// plane, in the given reading.
Eigen::Vector3d stj_direction(StjReading reading, double deg_xz, double deg_xy);

// A closed interval [lo, hi].
struct RobotGeometry {
  // --- [S] the dissertation's numbers (§3.3) ---
  std::array<Eigen::Vector3d, 2> base_points{Eigen::Vector3d(0.10, -0.15, 0.0),
                                             Eigen::Vector3d(0.10, 0.15, 0.0)};  // B_i, base frame
  // A_i in the platform frame; their z is `platform_point_height` [A], not stored here.
  std::array<Eigen::Vector2d, 2> platform_points{Eigen::Vector2d(0.15, -0.06),
                                                 Eigen::Vector2d(0.15, 0.06)};
  double strut_height = 0.5;                  // height of the UAJ (z0) above the base, m
  Eigen::Vector2d platform_size{0.40, 0.20};  // length (x) × width (y), m
  Eigen::Vector2d base_size{0.60, 0.40};      // m
  double stj_angle_xz_deg = 23.0;             // STJ angle with the x_p z_p plane
  double stj_angle_xy_deg = 41.0;             // STJ angle with the x_p y_p plane
  Interval d1_range{0.035, 0.056};            // heel-to-malleolar-line distance D1, m
  Interval d2_range{0.054, 0.093};            // UAJ height above the sole D2, m
  double d1_mean = 0.0483;                    // m (seed: 4.83 cm, SD 0.68 cm)
  double d2_mean = 0.0729;                    // m (seed: "7.29m", a typo for 7.29 cm)
  // The patient setting of the two adjusting screws (defaults: the seed's means).
  double d1 = 0.0483;
  double d2 = 0.0729;

  // --- named readings and assumptions ---
  StjReading stj_reading = StjReading::literal;  // default L (docs/kinematics.md §2.1)
  // [A] A_i lie on the platform plane z_p = 0; a nonzero value lifts both S-joint centres.
  double platform_point_height = 0.0;
  // [A] z0 = −y_b, so that +θ_dp lifts the toes (dorsiflexion); false gives z0 = +y_b.
  bool dorsiflexion_positive = true;
  // [A] z1 = −u_s, so that +θ_ie is eversion; false gives z1 = +u_s.
  bool eversion_positive = true;
  // [A] P_f = O_p is directly under the ankle: O_p = (platform_origin_x, 0, strut_height − D2)
  // with platform_origin_x = 0.
  double platform_origin_x = 0.0;
  // [A] the STJ passes through the heel point P6 = (−D1, heel_point_y, strut_height − D2 +
  // heel_point_height): on the platform midline (y = 0) and at sole level (height 0).
  double heel_point_y = 0.0;
  double heel_point_height = 0.0;
};

// The default instance: the seed's numbers, the L reading, the seed's mean D1, D2.
RobotGeometry seed_robot_geometry();

// The same geometry with the screws set to (d1, d2).
RobotGeometry with_settings(RobotGeometry geometry, double d1, double d2);

// Joint axes at the neutral pose, in the base frame. The direction is the joint's z axis
// (rotation sign of θ_dp, θ_ie by the right-hand rule).
Axis3 uaj_axis(const RobotGeometry& g);          // R1: through (0, 0, strut_height)
Axis3 stj_axis_neutral(const RobotGeometry& g);  // C1 at θ_dp = 0, through the heel point
Eigen::Vector3d platform_origin_neutral(const RobotGeometry& g);  // O_p at neutral, base frame
Eigen::Vector3d platform_point(const RobotGeometry& g, int leg);  // A_i in the platform frame

// Grübler-Kutzbach mobility N = 6(n − j − 1) + Σ f_i of a spatial mechanism.
int grubler_mobility(int bodies, int joints, int joint_freedoms);

// The mobility count of the robot with C1's slide locked after adjustment (C1 counts 1 DOF):
// n = 7 bodies (base with strut, platform, the link between R1 and C1, two cylinders and two rods
// of the legs), j = 8 joints (R1, C1, 2 U, 2 P, 2 S), Σf = 14, so N = 2. Why the slide must be
// locked, and the dissertation's n = 8, j = 9: docs/kinematics.md §2.2.
struct RobotMobility {
  int bodies = 7;
  int joints = 8;
  int joint_freedoms = 14;
  int mobility = 0;     // with the locked slide: 2
  int seed_bodies = 8;  // the seed's count
  int seed_joints = 9;
  int seed_mobility = 0;        // 6(8 − 9 − 1) + 14 = 2
  int free_slide_mobility = 0;  // C1 with its slide free: 3
};
RobotMobility robot_mobility();

}  // namespace arcid
