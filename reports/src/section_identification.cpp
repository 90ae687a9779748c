// Report sections of identification-simulated (Fig. 5) and identification-experimental (Fig. 6).
#include <algorithm>
#include <cmath>

#include "rank_correlation.hpp"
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
  // The seed's finding, checked: rank 3 of 4 for the plane fit, the best O4 set, and whether a
  // larger O4 goes with a smaller axis error (Spearman's rank correlation over the pose sets).
  struct SetResult {
    std::string name;
    double o4, angle;
  };
  std::vector<SetResult> sets;
  bool plane_rank3 = true;
  for (std::size_t r = 0; r < o.rows(); ++r) {
    if (o.at(r, "jacobian") != "plane") continue;
    plane_rank3 = plane_rank3 && o.at(r, "rank") == "3";
    sets.push_back({o.at(r, "pose_set"), o.number(r, "o4"),
                    cell(s, o.at(r, "pose_set"), "svd+geometric3d", "median_axis_angle_deg")});
  }
  ctx.doc.heading(3, "Finding");
  if (sets.empty()) {
    ctx.doc.paragraph("observability.csv has no plane-Jacobian rows.");
    return;
  }
  const auto best = [&](auto better) {
    return *std::min_element(sets.begin(), sets.end(), better);
  };
  const SetResult max_o4 = best([](const auto& a, const auto& b) { return a.o4 > b.o4; });
  const SetResult min_error = best([](const auto& a, const auto& b) { return a.angle < b.angle; });
  std::vector<double> o4s, angles;
  for (const SetResult& x : sets) {
    o4s.push_back(x.o4);
    angles.push_back(x.angle);
  }
  const double spearman = spearman_rho(o4s, angles);
  std::vector<std::string> findings{
      std::string("Plane fit Jacobian: ") +
          (plane_rank3 ? "rank 3 of 4 for every pose set: only the 4th singular value vanishes "
                         "(the scale gauge of (A, B, C, D)), as the seed found."
                       : "NOT rank 3 for every pose set (see the table)."),
      "Largest O4 of the plane Jacobian: " + max_o4.name + " (" + fmt(max_o4.o4) +
          "); smallest median STJ angle error: " + min_error.name + " (" + fmt(min_error.angle) +
          "°). Spearman rank correlation of O4 with the axis error over the " +
          std::to_string(sets.size()) + " pose sets: " + fmt(spearman) +
          " (−1: a larger O4 always gives a smaller error)."};
  const auto find_set = [&](const std::string& name) {
    return std::find_if(sets.begin(), sets.end(), [&](const auto& x) { return x.name == name; });
  };
  const auto equal = find_set("equal_41_full"), clustered = find_set("clustered_ends_41");
  if (equal != sets.end() && clustered != sets.end()) {
    std::string text =
        "Equally spaced vs clustered at the ends (41 points over the same range): O4 " +
        fmt(equal->o4) + " vs " + fmt(clustered->o4) + ", median axis error " + fmt(equal->angle) +
        "° vs " + fmt(clustered->angle) + "°. ";
    if (clustered->o4 > equal->o4) {
      // 1 = the largest O4 (ties share the better place).
      const auto equal_rank = 1 + static_cast<std::size_t>(std::count_if(
                                      sets.begin(), sets.end(),
                                      [&](const SetResult& x) { return x.o4 > equal->o4; }));
      text +=
          "The seed's statement that many EQUALLY DISTRIBUTED points maximise O is not "
          "reproduced: for a fixed range and count, poses pushed to the ends of the range give "
          "the larger O4 (the information about a circle's centre grows with the spread of "
          "the points about their mean angle, as in optimal experiment design)";
      text += clustered->angle < equal->angle ? " and the smaller axis error. "
                                              : ", though not a smaller axis error. ";
      text += "Equal spacing ranks " + std::to_string(equal_rank) + " of " +
              std::to_string(sets.size()) + " by O4.";
    } else {
      text += "Equal spacing gives the larger O4, as the seed found.";
    }
    findings.push_back(text);
  }
  ctx.doc.bullets(findings);
}

}  // namespace arcid::reports
