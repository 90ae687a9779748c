#include "arcid/kinematics/robot/design_findings.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace arcid {
namespace {

// Half a unit of the last printed digit of the seed's values: what "reproduces" means.
bool agrees(double computed, double seed, double half_unit) {
  return std::abs(computed - seed) <= half_unit;
}

std::string leg_length_finding(const DesignCheck& c, const SeedDesignValues& seed) {
  std::ostringstream s;
  s << std::setprecision(4);
  const auto seed_range = [&] {
    std::ostringstream r;
    r << '[' << seed.leg_length.lo << ", " << seed.leg_length.hi << "] m";
    return r.str();
  }();
  if (agrees(c.leg_length.lo, seed.leg_length.lo, 0.005) &&
      agrees(c.leg_length.hi, seed.leg_length.hi, 0.005)) {
    s << "The leg-length range agrees with the seed's " << seed_range << '.';
  } else {
    s << "The leg-length range [" << c.leg_length.lo << ", " << c.leg_length.hi
      << "] m differs from the seed's " << seed_range
      << ": the seed does not say where the joint centres A_i, B_i sit relative to the platform "
         "and base planes nor where the platform is under the ankle, so the range rests on the "
         "assumptions listed; the extremes are at theta_dp = "
      << c.at_shortest.theta_dp_deg << " and " << c.at_longest.theta_dp_deg << " deg.";
  }
  return s.str();
}

std::string seed_mode_finding(const DesignCheck& c, const DesignRequirements& r,
                              const SeedDesignValues& seed) {
  const DesignRequirements seed_requirements;
  std::ostringstream s;
  s << std::setprecision(4);
  if (r.ankle_torque != seed_requirements.ankle_torque ||
      r.angular_velocity != seed_requirements.angular_velocity) {
    s << "The requirements differ from the seed's " << seed_requirements.ankle_torque << " N·m and "
      << seed_requirements.angular_velocity << " rad/s, so its values are not comparable.";
    return s.str();
  }
  if (c.settings.size() == 1) {
    s << "At this single setting seed mode needs " << c.seed_min_actuator_force << " N and "
      << c.seed_min_actuator_speed << " m/s; the seed's " << seed.min_actuator_force << " N and "
      << seed.min_actuator_speed << " m/s are extremes over the whole D1, D2 range.";
    return s.str();
  }
  const bool force_ok = agrees(c.seed_min_actuator_force, seed.min_actuator_force, 0.5);
  const bool speed_ok = agrees(c.seed_min_actuator_speed, seed.min_actuator_speed, 0.05);
  s << "Seed mode (max over the workspace of sqrt(lambda_max(C)) = " << c.a_omega_max << " m) "
    << (force_ok && speed_ok ? "reproduces" : "does not reproduce") << " the seed's "
    << seed.min_actuator_force << " N and " << seed.min_actuator_speed
    << " m/s to their printed digits";
  if (!force_ok && std::isfinite(c.seed_min_actuator_force)) {
    s << " (the force rounds to " << std::lround(c.seed_min_actuator_force) << " N)";
  }
  s << ". These are best-case bounds: M has rank 2, so only the largest eigenvalue gives a "
       "finite bound, and the seed takes it at the most favourable pose (the least favourable "
       "pose has sqrt(lambda_max(C)) = "
    << c.a_omega_max_lowest << " m).";
  return s.str();
}

std::string constrained_mode_finding(const DesignCheck& c, const DesignRequirements& r) {
  std::ostringstream s;
  s << std::setprecision(4);
  s << "The constrained mode restricts the platform to the twists the passive chain allows "
       "(J_q = J^-1 S): the speed bound becomes "
    << c.constrained_min_actuator_speed << " m/s";
  if (c.singular_inside_workspace) {
    s << ", and det J_q changes sign inside the workspace (min sigma(J_q) = "
      << c.min_singular_value << " m at theta_dp = " << c.at_min_singular_value.theta_dp_deg
      << " deg, theta_ie = " << c.at_min_singular_value.theta_ie_deg
      << " deg), so no finite actuator force holds every ankle torque of " << r.ankle_torque
      << " N·m throughout the workspace (the grid's largest need is " << c.grid_max_actuator_force
      << " N; at neutral " << c.neutral_actuator_force << " N).";
  } else {
    s << " and the force bound " << c.constrained_min_actuator_force
      << " N; det J_q keeps its sign (closest approach sigma_min = " << c.min_singular_value
      << " m).";
  }
  return s.str();
}

std::string reading_description(StjReading r) {
  switch (r) {
    case StjReading::literal:
      return "L (true line-plane angles)";
    case StjReading::elevation:
      return "S (41° true elevation, 23° azimuth of the horizontal projection)";
    case StjReading::projections:
      return "P (both angles are projections, Isman-Inman)";
  }
  return "?";
}

}  // namespace

std::vector<std::string> design_assumptions(const RobotGeometry& g) {
  std::ostringstream stj, heel, points, origin;
  const Eigen::Vector3d u = stj_direction(g.stj_reading, g.stj_angle_xz_deg, g.stj_angle_xy_deg);
  stj << std::setprecision(4) << "STJ reading " << reading_description(g.stj_reading) << ": u_s = ("
      << u.x() << ", " << u.y() << ", " << u.z() << ")";
  points << "A_i at height " << g.platform_point_height << " m above the platform plane";
  origin << "O_p directly under the ankle, x offset " << g.platform_origin_x << " m";
  heel << "STJ through the heel point (-D1, " << g.heel_point_y << ", sole + "
       << g.heel_point_height << ") m";
  return {
      stj.str(),
      "base frame at the centre of the base plate: x forward, y left (medial), z up",
      points.str(),
      g.dorsiflexion_positive ? "z0 = -y_b: +theta_dp is dorsiflexion"
                              : "z0 = +y_b: +theta_dp is plantarflexion",
      g.eversion_positive ? "z1 = -u_s: +theta_ie is eversion"
                          : "z1 = +u_s: +theta_ie is inversion",
      origin.str(),
      heel.str(),
      "C1's slide locked at the patient setting (Grübler mobility 2)",
  };
}

std::vector<std::string> design_findings(const DesignCheck& check, const DesignRequirements& r) {
  const SeedDesignValues seed;
  return {leg_length_finding(check, seed), seed_mode_finding(check, r, seed),
          constrained_mode_finding(check, r)};
}

}  // namespace arcid
