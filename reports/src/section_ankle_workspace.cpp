// Report section of ankle-workspace: Tables 1–3 and Fig. 2 beside the seed's numbers.
#include <cmath>
#include <sstream>

#include "gnuplot.hpp"
#include "sections.hpp"

namespace arcid::reports {

void render_ankle_workspace(const SectionContext& ctx) {
  const Table w = Table::read(ctx.dir / "workspace.csv");
  const struct {
    const char* table;
    const char* caption;
  } tables[] = {{"table1",
                 "Table 1: coordinate ranges of P_f (mm, table axes X anterior, Y "
                 "medial, Z up, relative to standing)."},
                {"table2",
                 "Table 2: orientation ranges (deg, R = Rz(γ)·Ry(β)·Rx(α), knee-frame "
                 "labels)."},
                {"table3", "Table 3: extended coordinate ranges under axis uncertainty (mm)."},
                {"axis_angles", "Angles between axes (deg, as lines)."}};
  std::vector<std::string> notes;
  for (const auto& spec : tables) {
    std::vector<std::vector<std::string>> rows;
    double worst = 0.0;
    for (const auto r : w.where("table", spec.table)) {
      const double dmin = w.number(r, "min") - w.number(r, "seed_min");
      const double dmax = w.number(r, "max") - w.number(r, "seed_max");
      worst = std::max({worst, std::abs(dmin), std::abs(dmax)});
      rows.push_back({w.at(r, "quantity"), fmt(w.number(r, "min"), 4),
                      fmt(w.number(r, "seed_min"), 4), fmt(dmin, 2), fmt(w.number(r, "max"), 4),
                      fmt(w.number(r, "seed_max"), 4), fmt(dmax, 2)});
    }
    ctx.doc.table({"quantity", "min", "seed min", "Δ", "max", "seed max", "Δ"}, rows, spec.caption);
    notes.push_back(
        std::string(spec.table) + ": largest difference from the seed " + fmt(worst, 3) + " " +
        (std::string(spec.table) == "table1" || std::string(spec.table) == "table3" ? "mm"
                                                                                    : "deg"));
  }
  const Table s = Table::read(ctx.dir / "surface.csv");
  std::ostringstream data;
  std::string last_dp;
  for (std::size_t r = 0; r < s.rows(); ++r) {
    if (!last_dp.empty() && s.at(r, "dp_deg") != last_dp) data << '\n';  // splot grid lines
    last_dp = s.at(r, "dp_deg");
    data << s.at(r, "x_mm") << ' ' << s.at(r, "y_mm") << ' ' << s.at(r, "z_mm") << ' '
         << s.at(r, "roll_deg") << ' ' << s.at(r, "pitch_deg") << ' ' << s.at(r, "yaw_deg") << '\n';
  }
  if (render_figure(ctx.figures, "ankle_workspace_position", data.str(),
                    "set xlabel 'X (mm)'\nset ylabel 'Y (mm)'\nset zlabel 'Z (mm)'\n"
                    "set view 60,30\nunset key\nset pm3d depthorder\nset palette rgb 33,13,10\n"
                    "set cblabel 'Z (mm)'\n"
                    "splot 'ankle_workspace_position.dat' using 1:2:3:3 with pm3d\n")) {
    ctx.doc.figure("ankle_workspace_position",
                   "Fig. 2(a): the surface traced by P_f over the full input ranges (colour: "
                   "height Z). Look at its extent against Table 1.");
  }
  if (render_figure(ctx.figures, "ankle_workspace_orientation", data.str(),
                    "set xlabel 'roll (deg)'\nset ylabel 'pitch (deg)'\nset zlabel 'yaw (deg)'\n"
                    "set view 60,30\nunset key\nset pm3d depthorder\nset palette rgb 33,13,10\n"
                    "set cblabel 'yaw (deg)'\n"
                    "splot 'ankle_workspace_orientation.dat' using 4:5:6:6 with pm3d\n")) {
    ctx.doc.figure("ankle_workspace_orientation",
                   "Fig. 2(b): the rotation workspace (roll, pitch, yaw) of the foot (colour: "
                   "yaw). Look at its extent against Table 2.");
  }
  ctx.doc.heading(3, "Finding");
  notes.push_back(
      "Tables 1, 2 and the axis angles are reproduced by the Dul & Johnson-derived model "
      "(docs/kinematics.md §1.2-1.3: Table 2 within its rounding, Table 1 within ~1.4 mm). "
      "Table 3 is not reproducible (docs/kinematics.md §1.6): the seed gives neither the "
      "uncertainty intervals nor which parameters "
      "vary, and its Y range does not even contain its own Table 1 range; our numbers use "
      "Isman & Inman ±1 SD on the axis directions.");
  ctx.doc.bullets(notes);
  ctx.summary = {
      "The ankle model's workspace: coordinate and orientation ranges of the foot "
      "(the seed's Tables 1–3 and Fig. 2).",
      notes.front() + "; " + notes[1] + ".", notes.back()};
}

}  // namespace arcid::reports
