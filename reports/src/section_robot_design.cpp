// Report section of robot-design: the seed's design numbers beside ours, both modes.
#include <cmath>
#include <sstream>

#include "gnuplot.hpp"
#include "sections.hpp"

namespace arcid::reports {

void render_robot_design(const SectionContext& ctx) {
  const Table d = Table::read(ctx.dir / "design.csv");
  std::vector<std::vector<std::string>> rows;
  for (std::size_t r = 0; r < d.rows(); ++r) {
    rows.push_back({d.at(r, "mode"), d.at(r, "quantity"), d.at(r, "unit"),
                    fmt(d.number(r, "value"), 4), fmt(d.number(r, "seed"), 4)});
  }
  ctx.doc.table({"mode", "quantity", "unit", "arcid", "seed"}, rows,
                "Design check over θdp ∈ [−40°, 30°] × θie ∈ [−20°, 20°] × D1, D2 settings.");
  const auto value = [&d](const std::string& mode, const std::string& q) {
    for (const auto r : d.where("quantity", q)) {
      if (d.at(r, "mode") == mode) return d.number(r, "value");
    }
    return std::nan("");
  };
  std::vector<std::string> findings;
  findings.push_back(
      "Seed mode (largest-eigenvalue bounds of M's rotational block): minimum "
      "actuator force " +
      fmt(value("seed", "min_actuator_force"), 4) + " N (seed 675 N) and speed " +
      fmt(value("seed", "min_actuator_speed"), 3) +
      " m/s (seed 2.1 m/s): the seed's numbers follow from max √λmax(C) = " +
      fmt(value("seed", "a_omega_max"), 4) + " m.");
  findings.push_back("Leg lengths [" + fmt(value("geometry", "leg_length_min"), 3) + ", " +
                     fmt(value("geometry", "leg_length_max"), 3) +
                     "] m against the seed's [0.31, 0.56] m; the difference comes from the "
                     "assumed platform placement (docs/kinematics.md §2.1 [A]), which the "
                     "seed does not give.");
  const bool singular = value("constrained", "singular_inside_workspace") > 0.5;
  findings.push_back(
      std::string("Constrained mode (the twists the passive chain allows, J_q = J⁻¹S): ") +
      (singular ? "det J_q changes sign inside the workspace, so no finite actuator force holds "
                  "every ankle torque everywhere; at neutral 200 N·m needs " +
                      fmt(value("constrained", "neutral_actuator_force"), 4) +
                      " N. The seed's rank-2 eigenvalue bound hides this singularity."
                : "no singularity inside the workspace; minimum actuator force " +
                      fmt(value("constrained", "min_actuator_force"), 4) + " N.") +
      " Minimum actuator speed for 10 rad/s: " +
      fmt(value("constrained", "min_actuator_speed"), 3) + " m/s.");
  const Table s = Table::read(ctx.dir / "singularity.csv");
  std::vector<std::vector<std::string>> srows;
  for (std::size_t r = 0; r < s.rows(); ++r) {
    srows.push_back({fmt(100 * s.number(r, "d1_m"), 3), fmt(100 * s.number(r, "d2_m"), 3),
                     s.at(r, "sign_change") == "1" ? "yes" : "no",
                     fmt(s.number(r, "min_sigma_m"), 3),
                     fmt(s.number(r, "crossing_theta_dp_deg"), 3)});
  }
  ctx.doc.table({"D1 (cm)", "D2 (cm)", "det J_q changes sign", "min σ(J_q) (m)",
                 "singular θdp at θie = 0 (°)"},
                srows, "Singular configurations per setting of the adjusting screws.");
  const Table t = Table::read(ctx.dir / "trajectory.csv");
  if (t.rows() > 0) {
    std::ostringstream data;
    for (std::size_t r = 0; r < t.rows(); ++r) {
      data << t.at(r, "time_s") << ' ' << t.at(r, "leg1_m") << ' ' << t.at(r, "leg2_m") << ' '
           << t.at(r, "leg1_velocity_mps") << ' ' << t.at(r, "leg2_velocity_mps") << '\n';
    }
    if (render_figure(ctx.figures, "robot_trajectory", data.str(),
                      "set multiplot layout 2,1\nset grid\nset ylabel 'leg length (m)'\n"
                      "plot 'robot_trajectory.dat' using 1:2 with lines title 'L_1', '' using "
                      "1:3 with lines title 'L_2'\nset xlabel 't (s)'\nset ylabel 'leg speed "
                      "(m/s)'\nplot 'robot_trajectory.dat' using 1:4 with lines title 'dL_1/dt', "
                      "'' using 1:5 with lines title 'dL_2/dt'\nunset multiplot\n",
                      860, 640)) {
      ctx.doc.figure("robot_trajectory",
                     "Leg lengths (top, m) and speeds (bottom, m/s) over the default sine-sweep "
                     "exercise. Look at the peak speeds against the actuator speed above.");
    }
  }
  ctx.doc.heading(3, "Finding");
  ctx.doc.bullets(findings);
  ctx.summary = {
      "The 2-DOF ankle robot's design check: actuator force and speed, leg lengths and "
      "singularities over the workspace.",
      findings.front(), findings.back()};
}

}  // namespace arcid::reports
