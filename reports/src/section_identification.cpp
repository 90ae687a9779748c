// Report sections of identification-simulated (Fig. 5) and identification-experimental (Fig. 6).
#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "findings.hpp"
#include "gnuplot.hpp"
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

std::vector<Metric> identification_metrics() {
  return {
      {"failure_rate", "se_failure_rate", "failure rate", "", 0.0},
      {"median_axis_angle_deg", "se_median_axis_angle_deg", "median STJ direction error", "°", 0.0},
      {"median_axis_distance", "se_median_axis_distance", "median STJ position error", "mm", 0.0},
      {"median_uaj_angle_deg", "se_median_uaj_angle_deg", "median UAJ direction error", "°", 0.0},
      {"median_uaj_distance", "se_median_uaj_distance", "median UAJ position error", "mm", 0.0},
      {"median_a_error", "se_median_a_error", "median D-H a error", "mm", 0.0},
      {"median_uaj_stj_angle_error_deg", "se_median_uaj_stj_angle_error_deg",
       "median UAJ–STJ angle error", "°", 0.0},
      {"median_radius_error", "se_median_radius_error", "median STJ |R̂ − R|", "mm", 0.0},
      {"q_median_ratio", "se_q_median_ratio", "median q / 5.348 (STJ circle)", "", 1.0}};
}

const Metric& metric_named(const std::string& column) {
  static const std::vector<Metric> all = identification_metrics();
  for (const auto& m : all) {
    if (m.column == column) return m;
  }
  return all.front();
}

constexpr const char* kLinear = "svd+projected:riemann";  // the seed's linear method
constexpr const char* kNonlinear = "lm+constrained";      // the seed's nonlinear method

// The seed's figures 5 and 6 as it presents them: linear against nonlinear identification, one
// bar per method and parameter with its error bar; here the bar is the median over all trials
// and the error bar the 25th–75th percentile, per noise level.
bool seed_figure(const SectionContext& ctx, const Table& summary, const Table& trials,
                 const std::string& stem, const std::vector<std::string>& scenarios) {
  const struct {
    const char* column;
    const char* title;
  } panels[] = {{"axis_angle_deg", "STJ direction error (°)"},
                {"axis_distance", "STJ position error (mm)"},
                {"uaj_angle_deg", "UAJ direction error (°)"},
                {"a_error", "D-H a error (mm)"}};
  std::ostringstream data;
  for (const auto& panel : panels) {
    for (const char* method : {kLinear, kNonlinear}) {
      for (std::size_t k = 0; k < scenarios.size(); ++k) {
        std::vector<double> v;
        for (const auto r : trials.where("method", method)) {
          if (trials.at(r, "scenario") != scenarios[k]) continue;
          v.push_back(trials.at(r, "failed") == "1" ? INFINITY
                                                    : std::abs(trials.number(r, panel.column)));
        }
        v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }),
                v.end());
        std::sort(v.begin(), v.end());
        const auto q = [&](double p) {
          if (v.empty()) return std::nan("");
          const double x = v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1))];
          return std::isinf(x) ? std::nan("") : x;
        };
        data << k << ' ' << q(0.5) << ' ' << q(0.25) << ' ' << q(0.75) << '\n';
      }
      data << "\n\n";
    }
  }
  std::string tics = "(";
  for (std::size_t k = 0; k < scenarios.size(); ++k) {
    const std::string sigma = summary.at(summary.where("scenario", scenarios[k]).front(), "sigma");
    tics += (k ? ", \"" : "\"") + sigma + " mm\" " + std::to_string(k);
  }
  tics += ")";
  std::ostringstream body;
  body << "set multiplot layout 1,4\nset style fill solid 0.5 border -1\nset boxwidth 0.35\n"
       << "set logscale y\nset grid ytics\nset xtics " << tics << " font ',8'\n"
       << "set xrange [-0.6:" << scenarios.size() - 0.4 << "]\nset xlabel 'noise σ' font ',9'\n"
       << "set key top left font ',8'\nset offsets 0, 0, graph 0.35, 0\n";
  int block = 0;
  for (const auto& panel : panels) {
    body << "set title '" << panel.title << "' font ',10'\nset ylabel '" << panel.title
         << "' font ',9'\nplot '" << stem << ".dat' index " << block
         << " using ($1-0.18):2 with boxes lc rgb '#4477aa' title 'linear (SVD + Riemann)', '' "
         << "index " << block << " using ($1-0.18):2:3:4 with yerrorbars lc rgb 'black' pt 0 "
         << "notitle, '' index " << block + 1
         << " using ($1+0.18):2 with boxes lc rgb '#ee6677' title 'nonlinear (LM + sphere)', '' "
         << "index " << block + 1
         << " using ($1+0.18):2:3:4 with yerrorbars lc rgb 'black' pt 0 notitle\n";
    block += 2;
    body << "unset key\n";  // one legend, in the first panel
  }
  body << "unset multiplot\n";
  return render_figure(ctx.figures, stem, data.str(), body.str(), 1200, 380);
}

}  // namespace

void render_identification(const SectionContext& ctx) {
  const Table s = Table::read(ctx.dir / "summary.csv");
  ctx.doc.paragraph(
      "Both ankle axes are identified from the two arcs of the marker P8 on the model (the seed's "
      "Figs. 5 and 6 give no numbers, so the comparison is against the model's ground truth). "
      "Methods: svd+projected:<2D fitter> is the seed's linear method (with Riemann its choice), "
      "lm/tsvd-gn+constrained its nonlinear method (sphere residuals ‖p − c‖² − R², Kåsa's "
      "objective, constrained to the plane), svd+geometric3d the orthogonal-distance "
      "maximum-likelihood circle. Errors: STJ axis direction (angle between lines) and position "
      "(distance of the true centre from the estimated axis), UAJ direction and position, the "
      "common normal length a, the UAJ–STJ angle, and q (6 dof) of the STJ circle against its "
      "KCR bound. Medians are over all trials, a failed identification counting as an infinite "
      "error.");
  std::vector<std::string> findings, seed;
  std::string seed_position;  // the linear-vs-nonlinear position claim at the last noise level
  const auto scenarios = s.distinct("scenario");
  for (const auto& scenario : scenarios) {
    std::vector<std::vector<std::string>> rows;
    for (const auto r : s.where("scenario", scenario)) {
      rows.push_back(
          {s.at(r, "method"), fmt(s.number(r, "failure_rate")),
           fmt_se(s.number(r, "median_axis_angle_deg"), s.number(r, "se_median_axis_angle_deg")),
           fmt_se(s.number(r, "median_axis_distance"), s.number(r, "se_median_axis_distance")),
           fmt_se(s.number(r, "median_uaj_angle_deg"), s.number(r, "se_median_uaj_angle_deg")),
           fmt_se(s.number(r, "median_uaj_distance"), s.number(r, "se_median_uaj_distance")),
           fmt_se(s.number(r, "median_a_error"), s.number(r, "se_median_a_error")),
           fmt(s.number(r, "median_uaj_stj_angle_error_deg")), fmt(s.number(r, "q_median_ratio"))});
    }
    const auto first = s.where("scenario", scenario).front();
    ctx.doc.table(
        {"method", "failure rate", "STJ angle (°)", "STJ position (mm)", "UAJ angle (°)",
         "UAJ position (mm)", "a error (mm)", "UAJ–STJ angle err. (°)", "median q / 5.348"},
        rows,
        scenario + ": " + s.at(first, "dp_points") + " DP + " + s.at(first, "ie_points") +
            " IE points, σ = " + s.at(first, "sigma") + " mm, " + s.at(first, "trials") +
            " trials (medians over all trials ± one standard error).");
    for (auto& line : every_metric_findings(s, scenario, identification_metrics())) {
      findings.push_back(scenario + ", " + line);
    }
    for (const char* column : {"median_axis_angle_deg", "median_axis_distance", "median_a_error"}) {
      if (auto text = check_claim(
              s, scenario,
              {scenario + ": the linear method (SVD + Riemann) is at least as accurate as the "
                          "nonlinear one (LM + constrained sphere)",
               kLinear, kNonlinear, metric_named(column), true})) {
        if (std::string(column) == "median_axis_distance") seed_position = *text;
        seed.push_back(*text);
      }
    }
    auto projected = values(s, scenario, metric_named("median_axis_distance"));
    projected.erase(std::remove_if(projected.begin(), projected.end(),
                                   [](const MethodValue& v) {
                                     return v.method.rfind("svd+projected:", 0) != 0 ||
                                            v.method == kLinear;
                                   }),
                    projected.end());
    if (!projected.empty()) {
      const auto best = std::min_element(
          projected.begin(), projected.end(),
          [](const MethodValue& a, const MethodValue& b) { return a.value < b.value; });
      if (auto text =
              check_claim(s, scenario,
                          {scenario +
                               ": Riemann is the best 2D fit for the projected "
                               "arc (against " +
                               best->method + ")",
                           kLinear, best->method, metric_named("median_axis_distance"), false})) {
        seed.push_back(*text);
      }
    }
  }
  const Table trials = Table::read(ctx.dir / "trials.csv");
  const std::string last = scenarios.back();
  const std::string stem = ctx.manifest.value("experiment", std::string("identification"));
  std::string file = stem;
  std::replace(file.begin(), file.end(), '-', '_');
  const bool fig6 = stem.find("experimental") != std::string::npos;
  if (seed_figure(ctx, s, trials, file + "_seed_figure", scenarios)) {
    ctx.doc.figure(file + "_seed_figure",
                   std::string("As the seed's Fig. ") + (fig6 ? "6" : "5") +
                       ": linear (SVD plane + projected Riemann) against nonlinear (LM plane + "
                       "constrained sphere) identification, per parameter and noise level; bars: "
                       "median over all trials, error bars: 25th–75th percentile (log scale). "
                       "Look for pairs of bars that differ by more than their error bars.");
  }
  const struct {
    const char *metric, *suffix, *label, *look;
  } boxes[] = {{"axis_distance", "_stj_position", "STJ axis position error (mm)",
                "Look at the nonlinear (…+constrained) pipelines against the projected fits and "
                "geometric3d."},
               {"axis_angle_deg", "_stj_angle", "STJ axis direction error (°)",
                "Every svd+… pipeline takes its direction from the same SVD plane normal, so "
                "their boxes coincide."}};
  for (const auto& box : boxes) {
    if (boxplot_by_method(ctx, trials, last, box.metric, file + box.suffix, box.label, true)) {
      ctx.doc.figure(file + box.suffix, std::string(box.label) + " per method, " + last +
                                            " (all trials, log scale). " + box.look);
    }
  }
  // Fig. 6's statement: with the experimental protocol's fewer points the two methods deviate
  // more from each other than on the simulated one. Checked per noise level on the STJ position
  // error when the simulated run's folder sits beside this one.
  const auto simulated = ctx.dir.parent_path() / "identification-simulated" / "summary.csv";
  if (fig6 && std::filesystem::exists(simulated)) {
    const Table sim = Table::read(simulated);
    const Metric& position = metric_named("median_axis_distance");
    const auto gap = [&](const Table& t, const std::string& scenario,
                         const std::string& label) -> std::optional<MethodValue> {
      const MethodValue* lin = nullptr;
      const MethodValue* nonlin = nullptr;
      const auto vals = values(t, scenario, position);
      for (const auto& v : vals) {
        if (v.method == kLinear) lin = &v;
        if (v.method == kNonlinear) nonlin = &v;
      }
      if (lin == nullptr || nonlin == nullptr) return std::nullopt;
      return MethodValue{
          label, std::abs(lin->value - nonlin->value), std::hypot(lin->se, nonlin->se),
          std::max(lin->failure_rate, nonlin->failure_rate), std::max(lin->trials, nonlin->trials)};
    };
    for (const auto& scenario : scenarios) {
      const auto g_exp = gap(s, scenario, "experimental protocol");
      const auto g_sim = gap(sim, scenario, "simulated protocol");
      if (!g_exp || !g_sim) continue;
      const Comparison c = compare(*g_sim, *g_exp);
      const std::string verdict = !c.distinguishable                        ? "not settled"
                                  : c.better.method == "simulated protocol" ? "holds"
                                                                            : "does not hold";
      seed.push_back(
          "Seed (Fig. 6): with fewer points the deviation between the linear and the "
          "nonlinear method is larger — " +
          verdict + " at " + scenario + " (gap in median STJ position error between " + kLinear +
          " and " + kNonlinear + ": " + describe(c, "mm") + ").");
    }
  }
  ctx.doc.heading(3, "Finding");
  ctx.doc.bullets(findings);
  ctx.doc.heading(3, "The seed's statements");
  ctx.doc.bullets(seed);
  // Opening summary at the largest noise level, where differences are widest.
  const auto pos = values(s, last, metric_named("median_axis_distance"));
  std::string gap;
  const MethodValue* lin = nullptr;
  const MethodValue* nonlin = nullptr;
  for (const auto& v : pos) {
    if (v.method == kLinear) lin = &v;
    if (v.method == kNonlinear) nonlin = &v;
  }
  if (lin && nonlin) {
    gap = last + ", STJ position: " + describe(compare(*lin, *nonlin), "mm") + ".";
  }
  ctx.summary = {
      std::string("The two ankle axes identified from simulated marker arcs (") +
          (fig6 ? "the experimental protocol, 13 + 12 poses" : "66 + 41 poses") +
          "), linear against nonlinear against maximum-likelihood fits.",
      gap.empty() ? std::string("The seed's two methods are not both in this run.") : gap,
      seed_position.empty() ? std::string("The seed's statements could not be checked.")
                            : seed_position};
}

void render_observability(const SectionContext& ctx) {
  const Table o = Table::read(ctx.dir / "observability.csv");
  const Table s = Table::read(ctx.dir / "summary.csv");
  std::vector<std::vector<std::string>> rows;
  for (std::size_t r = 0; r < o.rows(); ++r) {
    if (o.at(r, "jacobian") == "circle3") continue;  // shown in the CSV; the seed's two steps here
    const std::string set = o.at(r, "pose_set");
    rows.push_back(
        {set, o.at(r, "jacobian"), o.at(r, "points"), o.at(r, "rank") + "/" + o.at(r, "parameters"),
         fmt(o.number(r, "o4")), fmt(o.number(r, "o1")), fmt(o.number(r, "o2")),
         fmt(o.number(r, "o3")), fmt(o.number(r, "o5")),
         o.at(r, "jacobian") == "plane"
             ? fmt_se(cell(s, set, "svd+geometric3d", "median_axis_angle_deg"),
                      cell(s, set, "svd+geometric3d", "se_median_axis_angle_deg")) +
                   " (" + fmt(100.0 * cell(s, set, "svd+geometric3d", "failure_rate"), 3) +
                   " % failed)"
             : std::string("")});
  }
  ctx.doc.table({"pose set", "Jacobian", "points", "rank", "O4 (seed's O)", "O1", "O2", "O3", "O5",
                 "median STJ angle err. (°) of geometric3d, σ = 0.4 mm, all trials"},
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
  const auto ranks = [&](auto key) {
    std::vector<std::size_t> order(sets.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return key(sets[a]) < key(sets[b]); });
    std::vector<double> rank(sets.size());
    for (std::size_t k = 0; k < order.size(); ++k) rank[order[k]] = static_cast<double>(k);
    return rank;
  };
  const auto o4_rank = ranks([](const SetResult& x) { return x.o4; });
  const auto angle_rank = ranks([](const SetResult& x) { return x.angle; });
  double d2 = 0.0;
  for (std::size_t k = 0; k < sets.size(); ++k) d2 += std::pow(o4_rank[k] - angle_rank[k], 2);
  const double n = static_cast<double>(sets.size());
  const double spearman = 1.0 - 6.0 * d2 / (n * (n * n - 1.0));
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
    // The axis errors of the two sets by the decision rule: a ranking only beyond 2 SE.
    const Metric angle = metric_named("median_axis_angle_deg");
    const auto pick = [&](const std::string& set) {
      for (const auto& v : values(s, set, angle)) {
        if (v.method == "svd+geometric3d") return std::optional<MethodValue>(v);
      }
      return std::optional<MethodValue>();
    };
    const auto eq = pick(equal->name), cl = pick(clustered->name);
    bool errors_differ = true;
    if (eq && cl) {
      MethodValue a = *eq, b = *cl;
      a.method = equal->name;
      b.method = clustered->name;
      const Comparison c = compare(a, b);
      errors_differ = c.distinguishable;
      text += "Axis errors: " + describe(c, "°") + ". ";
    }
    if (clustered->o4 > equal->o4) {
      const auto equal_rank = sets.size() - static_cast<std::size_t>(o4_rank[equal - sets.begin()]);
      text +=
          "The seed's statement that many EQUALLY DISTRIBUTED points maximise O is not "
          "reproduced: for a fixed range and count, poses pushed to the ends of the range give "
          "the larger O4 (the information about a circle's centre grows with the spread of "
          "the points about their mean angle, as in optimal experiment design)";
      text += !errors_differ ? ", with axis errors indistinguishable at this trial count. "
              : clustered->angle < equal->angle ? " and the smaller axis error. "
                                                : ", though not a smaller axis error. ";
      text += "Equal spacing ranks " + std::to_string(equal_rank) + " of " +
              std::to_string(sets.size()) + " by O4.";
    } else {
      text += "Equal spacing gives the larger O4, as the seed found.";
    }
    findings.push_back(text);
  }
  ctx.doc.bullets(findings);
  ctx.summary = {
      "Observability indices O1–O5 of the identification Jacobians over " +
          std::to_string(sets.size()) +
          " pose sets of the IE arc, and the STJ axis error each set gives (σ = 0.4 mm).",
      findings.size() > 1 ? findings[1] : findings.front(), findings.back()};
}

}  // namespace arcid::reports
