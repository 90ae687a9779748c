// `arcid robot design` and `tune`: the design check as text.
#include <iomanip>
#include <ostream>
#include <sstream>

#include "arcid/kinematics/robot/design_findings.hpp"
#include "robot_common.hpp"

namespace arcid::cli {

void print_design(std::ostream& os, const DesignCheck& c, const RobotGeometry& g,
                  const DesignCheckOptions& o) {
  const SeedDesignValues seed;
  const RobotMobility mob = robot_mobility();
  os << std::setprecision(4);
  os << "assumptions:\n";
  for (const std::string& a : design_assumptions(g)) os << "  - " << a << '\n';
  os << "mobility    N = 6(" << mob.bodies << " - " << mob.joints << " - 1) + "
     << mob.joint_freedoms << " = " << mob.mobility << " (seed: n = " << mob.seed_bodies
     << ", j = " << mob.seed_joints << ", N = " << mob.seed_mobility
     << "; with C1's slide free N = " << mob.free_slide_mobility << ")\n";
  os << "grid        theta_dp [" << o.workspace.theta_dp_deg.lo << ", "
     << o.workspace.theta_dp_deg.hi << "] x theta_ie [" << o.workspace.theta_ie_deg.lo << ", "
     << o.workspace.theta_ie_deg.hi << "] deg at " << o.step_deg << " deg, " << c.settings.size()
     << " (D1, D2) settings: " << c.poses << " poses\n\n";
  os << std::left << std::setw(40) << "" << std::setw(22) << "computed"
     << "seed\n";
  const auto range = [](const Interval& r) {
    std::ostringstream s;
    s << std::setprecision(4) << '[' << r.lo << ", " << r.hi << ']';
    return s.str();
  };
  os << std::setw(40) << "leg length (m)" << std::setw(22) << range(c.leg_length)
     << range(seed.leg_length) << '\n';
  os << "seed mode (max sqrt(lambda_max(C)) = " << c.a_omega_max << " m)\n";
  os << std::setw(40) << "  min actuator force (N)" << std::setw(22) << c.seed_min_actuator_force
     << seed.min_actuator_force << '\n';
  os << std::setw(40) << "  min actuator speed (m/s)" << std::setw(22) << c.seed_min_actuator_speed
     << seed.min_actuator_speed << '\n';
  os << "constrained mode (J_q = J^-1 S)\n";
  os << std::setw(40) << "  min actuator force (N)" << std::setw(22)
     << c.constrained_min_actuator_force << seed.min_actuator_force << '\n';
  os << std::setw(40) << "  min actuator speed (m/s)" << std::setw(22)
     << c.constrained_min_actuator_speed << seed.min_actuator_speed << '\n';
  os << std::setw(40) << "  min singular value of J_q (m)" << c.min_singular_value << '\n';
  os << std::setw(40) << "  singular inside workspace"
     << (c.singular_inside_workspace ? "yes" : "no") << '\n';
  for (const SettingSingularity& s : c.settings) {
    os << "    D1 = " << s.d1 << " m, D2 = " << s.d2
       << " m: " << (s.sign_change ? "det J_q changes sign" : "det J_q keeps its sign")
       << ", min sigma " << s.min_sigma << " m";
    if (!s.crossing_theta_dp_deg.empty()) {
      os << ", det = 0 at theta_dp =";
      for (double x : s.crossing_theta_dp_deg) os << ' ' << x;
      os << " deg (theta_ie = 0)";
    }
    os << '\n';
  }
  os << std::right << "\nnotes:\n";
  for (const std::string& n : design_findings(c, o.requirements)) os << "  - " << n << '\n';
}

}  // namespace arcid::cli
