// Report sections of identification-simulated (Fig. 5) and identification-experimental (Fig. 6).
#include <algorithm>
#include <cmath>

#include "sections.hpp"

namespace arcid::reports {
namespace {

double cell(const Table& s, const std::string& scenario, const std::string& method,
            const std::string& column) {
  for (const auto r : s.where("scenario", scenario)) {
    if (s.at(r, "method") == method) return s.number(r, column);
  }
  return std::nan("");
}

}  // namespace

void render_identification(const SectionContext& ctx) {
  const Table s = Table::read(ctx.dir / "summary.csv");
  ctx.doc.paragraph(
      "Both ankle axes are identified from the two arcs of the marker P8 on the model (the seed's "
      "Figs. 5 and 6 give no numbers, so the comparison is against the model's ground truth). "
      "Methods: svd+projected:<2D fitter> is the seed's linear method (with Riemann its choice), "
      "lm/tsvd-gn+constrained its nonlinear method, svd+geometric3d the orthogonal-distance "
      "maximum-likelihood circle. Errors: STJ axis direction (angle between lines) and position "
      "(distance of the true centre from the estimated axis), UAJ direction, the common normal "
      "length a, the UAJ–STJ angle, and q (6 dof) of the STJ circle against its KCR bound.");
  std::vector<std::string> findings;
  for (const auto& scenario : s.distinct("scenario")) {
    std::vector<std::vector<std::string>> rows;
    for (const auto r : s.where("scenario", scenario)) {
      rows.push_back(
          {s.at(r, "method"), fmt(s.number(r, "failure_rate")),
           fmt_se(s.number(r, "median_axis_angle_deg"), s.number(r, "se_median_axis_angle_deg")),
           fmt_se(s.number(r, "median_axis_distance"), s.number(r, "se_median_axis_distance")),
           fmt_se(s.number(r, "median_uaj_angle_deg"), s.number(r, "se_median_uaj_angle_deg")),
           fmt_se(s.number(r, "median_a_error"), s.number(r, "se_median_a_error")),
           fmt(s.number(r, "median_uaj_stj_angle_error_deg")), fmt(s.number(r, "q_median_ratio"))});
    }
    const auto first = s.where("scenario", scenario).front();
    ctx.doc.table({"method", "failure rate", "STJ angle (°)", "STJ position (mm)", "UAJ angle (°)",
                   "a error (mm)", "UAJ–STJ angle err. (°)", "median q / 5.348"},
                  rows,
                  scenario + ": " + s.at(first, "dp_points") + " DP + " + s.at(first, "ie_points") +
                      " IE points, σ = " + s.at(first, "sigma") + " mm, " + s.at(first, "trials") +
                      " trials (medians ± one standard error).");
    const double linear = cell(s, scenario, "svd+projected:riemann", "median_axis_angle_deg");
    const double nonlinear = cell(s, scenario, "lm+constrained", "median_axis_angle_deg");
    const double ml = cell(s, scenario, "svd+geometric3d", "median_axis_angle_deg");
    findings.push_back(scenario + ": median STJ direction error — linear (SVD + Riemann) " +
                       fmt(linear) + "°, nonlinear (LM + constrained sphere) " + fmt(nonlinear) +
                       "°, geometric3d " + fmt(ml) + "°; spread between the three " +
                       fmt(std::max({linear, nonlinear, ml}) / std::min({linear, nonlinear, ml})) +
                       "×.");
  }
  const Table trials = Table::read(ctx.dir / "trials.csv");
  const auto scenarios = s.distinct("scenario");
  const std::string last = scenarios.back();
  const std::string stem = ctx.manifest.value("experiment", std::string("identification"));
  std::string file = stem;
  std::replace(file.begin(), file.end(), '-', '_');
  if (boxplot_by_method(ctx, trials, last, "axis_angle_deg", file + "_stj_angle",
                        "STJ axis direction error (deg)", true)) {
    ctx.doc.figure(file + "_stj_angle", "STJ axis direction error per method, " + last + ".");
  }
  ctx.doc.heading(3, "Finding");
  ctx.doc.bullets(findings);
}

void render_observability(const SectionContext& ctx) {
  const Table o = Table::read(ctx.dir / "observability.csv");
  const Table s = Table::read(ctx.dir / "summary.csv");
  std::vector<std::vector<std::string>> rows;
  for (std::size_t r = 0; r < o.rows(); ++r) {
    if (o.at(r, "jacobian") == "circle3") continue;  // shown in the CSV; the seed's two steps here
    const std::string set = o.at(r, "pose_set");
    rows.push_back({set, o.at(r, "jacobian"), o.at(r, "points"),
                    o.at(r, "rank") + "/" + o.at(r, "parameters"), fmt(o.number(r, "o4")),
                    fmt(o.number(r, "o1")), fmt(o.number(r, "o2")), fmt(o.number(r, "o3")),
                    fmt(o.number(r, "o5")),
                    o.at(r, "jacobian") == "plane"
                        ? fmt(cell(s, set, "svd+geometric3d", "median_axis_angle_deg"))
                        : std::string("")});
  }
  ctx.doc.table({"pose set", "Jacobian", "points", "rank", "O4 (seed's O)", "O1", "O2", "O3", "O5",
                 "median STJ angle err. (°), σ = 0.4 mm"},
                rows,
                "Observability of the identification Jacobians (unscaled, at the true "
                "circle) over pose sets of the IE arc, and the axis error they give.");
  // The seed's finding, checked: rank 3 of 4 for the plane fit, and the best O4 set.
  std::string best;
  double best_o4 = -1;
  bool plane_rank3 = true;
  for (std::size_t r = 0; r < o.rows(); ++r) {
    if (o.at(r, "jacobian") != "plane") continue;
    plane_rank3 = plane_rank3 && o.at(r, "rank") == "3";
    if (o.number(r, "o4") > best_o4) {
      best_o4 = o.number(r, "o4");
      best = o.at(r, "pose_set");
    }
  }
  ctx.doc.heading(3, "Finding");
  ctx.doc.bullets(
      {std::string("Plane fit Jacobian: ") +
           (plane_rank3 ? "rank 3 of 4 for every pose set: only the 4th singular value vanishes "
                          "(the scale gauge of (A, B, C, D)), as the seed found."
                        : "NOT rank 3 for every pose set (see the table)."),
       "Largest O4 of the plane Jacobian: " + best +
           ". The seed's finding that many equally distributed points maximise O is checked "
           "against the rows above, and the Monte Carlo column shows whether a larger O gives a "
           "smaller axis error."});
}

}  // namespace arcid::reports
