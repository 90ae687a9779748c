// Report section of axis-methods: when is the arc method good enough?
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "gnuplot.hpp"
#include "sections.hpp"

namespace arcid::reports {
namespace {

// The reference arc pipeline (orthogonal-distance circle on the digitized point).
constexpr const char* kArc = "arc:svd+geometric3d";

// A cell's settings, read from its summary row.
struct Cell {
  std::string scenario;
  double rom, sigma, leakage, leakage_random, shank, proximal, sta, n;
};

Cell cell_of(const Table& s, std::size_t r) {
  return {s.at(r, "scenario"),
          s.number(r, "rom_deg"),
          s.number(r, "sigma"),
          s.number(r, "leakage_deg"),
          s.number(r, "leakage_random"),
          s.number(r, "shank_motion_deg"),
          s.number(r, "proximal_markers"),
          s.number(r, "sta_mm"),
          s.number(r, "n_poses")};
}

// Which factor a default-grid cell varies from the baseline ("" for the baseline itself, "mixed"
// for a full-grid cell that varies several).
std::string varied(const Cell& c, const Cell& base) {
  std::vector<std::string> v;
  if (c.rom != base.rom) v.push_back("rom");
  if (c.sigma != base.sigma) v.push_back("sigma");
  if (c.leakage != base.leakage || c.leakage_random != base.leakage_random) v.push_back("leakage");
  if (c.shank != base.shank || c.proximal != base.proximal) v.push_back("shank");
  if (c.sta != base.sta) v.push_back("sta");
  if (c.n != base.n) v.push_back("n");
  if (v.empty()) return "";
  return v.size() == 1 ? v.front() : "mixed";
}

std::string describe_cell(const Cell& c) {
  std::ostringstream o;
  o << "ROM " << c.rom << "°, σ " << c.sigma << " mm";
  if (c.leakage > 0)
    o << ", leakage " << c.leakage << "° " << (c.leakage_random ? "random" : "drift");
  if (c.shank > 0)
    o << ", shank " << c.shank << "° " << (c.proximal > 0 ? "with" : "without") << " shank markers";
  if (c.sta > 0) o << ", STA " << c.sta << " mm";
  o << ", " << c.n << " poses";
  return o.str();
}

struct Entry {
  std::string method;
  double value, se, failure;
};

std::vector<Entry> entries(const Table& s, const std::string& scenario, const std::string& metric) {
  std::vector<Entry> out;
  for (const auto r : s.where("scenario", scenario)) {
    out.push_back({s.at(r, "method"), s.number(r, "median_" + metric),
                   s.number(r, "se_median_" + metric), s.number(r, "failure_rate")});
  }
  return out;
}

// One line per metric: the best method, and the arc reference beside it, decided by two
// standard errors of the difference (ties are said to be ties).
std::string verdict(const std::vector<Entry>& e, const std::string& what, const std::string& unit) {
  const auto finite = [](const Entry& x) { return std::isfinite(x.value); };
  std::vector<Entry> ok;
  std::copy_if(e.begin(), e.end(), std::back_inserter(ok), finite);
  if (ok.empty()) return what + ": no method has a defined median (failures ≥ half).";
  const Entry best =
      *std::min_element(ok.begin(), ok.end(), [](auto& a, auto& b) { return a.value < b.value; });
  const auto arc = std::find_if(e.begin(), e.end(), [](auto& x) { return x.method == kArc; });
  std::string text = what + ": best " + best.method + " " + fmt(best.value) + unit + " (failures " +
                     fmt(100 * best.failure) + " %)";
  if (arc == e.end()) return text + ".";
  if (!std::isfinite(arc->value)) return text + "; " + kArc + " has no defined median.";
  const double diff = arc->value - best.value;
  const double se = std::hypot(arc->se, best.se);
  if (arc->method == best.method) {
    text += " — the arc method wins";
  } else if (!std::isfinite(se)) {
    text += "; " + std::string(kArc) + " " + fmt(arc->value) + unit +
            " (no standard error at this trial count: undecided)";
  } else if (diff < 2.0 * se) {
    text += "; " + std::string(kArc) + " " + fmt(arc->value) + unit +
            " is indistinguishable at this trial count";
  } else {
    text += "; " + std::string(kArc) + " " + fmt(arc->value) + unit + " is " +
            fmt(arc->value / best.value) + "× worse (" + fmt(diff / se, 2) + " SE)";
  }
  return text + ".";
}

// Lines of one metric against one factor, a block per method (gnuplot "index").
bool factor_figure(const SectionContext& ctx, const Table& s, const std::vector<Cell>& cells,
                   const std::vector<std::string>& methods, double (*x_of)(const Cell&),
                   const std::string& metric, const std::string& xlabel, const std::string& ylabel,
                   bool log_x, const std::string& stem) {
  std::ostringstream data, plot;
  plot << "set logscale y\n"
       << (log_x ? "set logscale x\n" : "") << "set xlabel '" << xlabel << "'\nset ylabel '"
       << ylabel << "'\nset key outside right font ',8'\nset grid\nplot ";
  int block = 0;
  for (const auto& m : methods) {
    std::vector<std::pair<double, double>> pts;
    for (const Cell& c : cells) {
      for (const auto r : s.where("scenario", c.scenario)) {
        const double v = s.number(r, "median_" + metric);
        if (s.at(r, "method") == m && std::isfinite(v) && v > 0) pts.push_back({x_of(c), v});
      }
    }
    if (pts.size() < 2) continue;
    std::sort(pts.begin(), pts.end());
    for (const auto& [x, y] : pts) data << x << ' ' << y << '\n';
    data << "\n\n";
    plot << (block ? ", " : "") << "'" << stem << ".dat' index " << block
         << " using 1:2 with linespoints title '" << m << "'";
    ++block;
  }
  plot << '\n';
  return block > 0 && render_figure(ctx.figures, stem, data.str(), plot.str());
}

}  // namespace

void render_axis_methods(const SectionContext& ctx) {
  const Table s = Table::read(ctx.dir / "summary.csv");
  std::vector<Cell> cells;
  for (const auto& name : s.distinct("scenario"))
    cells.push_back(cell_of(s, s.where("scenario", name).front()));
  if (cells.empty()) {
    ctx.doc.paragraph("summary.csv has no cells.");
    return;
  }
  const Cell base = cells.front();
  const std::vector<std::string> methods = s.distinct("method");

  // The three-line summary: the baseline and the cells where the arc method loses.
  int arc_loses = 0, arc_ties_or_wins = 0, undecided = 0;
  std::string worst_cell;
  double worst_ratio = 0.0;
  for (const Cell& c : cells) {
    const auto e = entries(s, c.scenario, "axis_angle_deg");
    const auto arc = std::find_if(e.begin(), e.end(), [](auto& x) { return x.method == kArc; });
    if (arc == e.end()) continue;
    double best = arc->value, best_se = arc->se;
    for (const auto& x : e) {
      if (std::isfinite(x.value) && x.value < best) {
        best = x.value;
        best_se = x.se;
      }
    }
    const double se = std::hypot(arc->se, best_se);
    if (std::isfinite(arc->value) && best < arc->value && !std::isfinite(se)) {
      ++undecided;
    } else if (!std::isfinite(arc->value) || arc->value - best > 2.0 * se) {
      ++arc_loses;
      const double ratio = std::isfinite(arc->value) ? arc->value / best : INFINITY;
      if (ratio > worst_ratio) {
        worst_ratio = ratio;
        worst_cell = describe_cell(c);
      }
    } else {
      ++arc_ties_or_wins;
    }
  }
  ctx.doc.paragraph(
      "Every axis method runs on the same simulated subjects, trials and noise draws: the arc "
      "pipelines on the digitized point P8, the marker-based methods on P8 alone (/P8) and on a "
      "4-marker foot plate (/plate). " +
      std::string(kArc) + " is best or statistically tied on the STJ direction in " +
      std::to_string(arc_ties_or_wins) + " of " + std::to_string(arc_ties_or_wins + arc_loses) +
      " decided conditions" +
      (undecided > 0 ? " (" + std::to_string(undecided) + " undecided: no standard error)" : "") +
      (arc_loses > 0 ? "; it loses in " + std::to_string(arc_loses) + ", worst " +
                           fmt(worst_ratio) + "× at " + worst_cell + "."
                     : ".") +
      " Medians count a failed trial as an infinite error; ties are differences under two "
      "standard errors.");

  std::vector<Cell> by_rom, by_leak, by_shank_with, by_shank_without, by_sta;
  for (const Cell& c : cells) {
    const std::string v = varied(c, base);
    if (v == "" || v == "rom") by_rom.push_back(c);
    if (v == "" || (v == "leakage" && c.leakage_random == 0)) by_leak.push_back(c);
    if (v == "" || (v == "shank" && c.proximal > 0)) by_shank_with.push_back(c);
    if (v == "" || (v == "shank" && c.proximal == 0)) by_shank_without.push_back(c);
    if (v == "" || v == "sta") by_sta.push_back(c);
  }
  if (factor_figure(
          ctx, s, by_rom, methods, [](const Cell& c) { return c.rom; }, "axis_angle_deg",
          "range of motion of each arc (deg)", "median STJ direction error (deg)", true,
          "axis_methods_rom")) {
    ctx.doc.figure("axis_methods_rom",
                   "STJ direction error against the arcs' range of motion (σ 0.4 mm, no protocol "
                   "error). Look at the slopes: single-point methods lose accuracy fastest as the "
                   "arc shortens.");
  }
  if (factor_figure(
          ctx, s, by_leak, methods, [](const Cell& c) { return c.leakage; }, "axis_angle_deg",
          "leakage of the held joint, drift (deg)", "median STJ direction error (deg)", false,
          "axis_methods_leakage")) {
    ctx.doc.figure("axis_methods_leakage",
                   "STJ direction error against leakage of the held joint (the 'fixed' UAJ "
                   "drifts during the IE arc). Isolated-arc methods assume the other joint still; "
                   "two-axis does not.");
  }
  for (const auto& [set, with] :
       {std::pair{&by_shank_with, true}, std::pair{&by_shank_without, false}}) {
    const std::string stem = with ? "axis_methods_shank_with" : "axis_methods_shank_without";
    if (factor_figure(
            ctx, s, *set, methods, [](const Cell& c) { return c.shank; }, "axis_angle_deg",
            "shank motion (deg, and mm of translation)", "median STJ direction error (deg)", false,
            stem)) {
      ctx.doc.figure(stem, std::string("STJ direction error against shank motion, ") +
                               (with ? "with" : "without") +
                               " shank markers to express the foot in the shank's frame.");
    }
  }
  if (factor_figure(
          ctx, s, by_sta, methods, [](const Cell& c) { return c.sta; }, "axis_angle_deg",
          "soft-tissue artefact on skin markers (mm)", "median STJ direction error (deg)", false,
          "axis_methods_sta")) {
    ctx.doc.figure("axis_methods_sta",
                   "STJ direction error against soft-tissue artefact (plates only: P8 is "
                   "digitized on bone, so the arc method and the /P8 variants do not see it).");
  }

  ctx.doc.heading(3, "Finding: which method is best in each condition");
  std::vector<std::vector<std::string>> rows;
  for (const Cell& c : cells) {
    rows.push_back({describe_cell(c),
                    verdict(entries(s, c.scenario, "axis_angle_deg"), "STJ direction", "°"),
                    verdict(entries(s, c.scenario, "axis_distance"), "STJ position", " mm"),
                    verdict(entries(s, c.scenario, "uaj_angle_deg"), "UAJ direction", "°"),
                    verdict(entries(s, c.scenario, "a_error"), "D-H a", " mm")});
  }
  ctx.doc.table({"condition", "STJ direction", "STJ position", "UAJ direction", "D-H a"}, rows,
                "Per condition: the best method by median error and where the arc reference " +
                    std::string(kArc) +
                    " stands (ties: under two standard errors of the "
                    "difference). Full numbers in summary.csv.");
  ctx.doc.paragraph(
      "The seed calls the arc method \"simple, accurate and robust\". Simple holds (one point, "
      "two closed-form or small fits). Accurate and robust hold where the table above says the "
      "arc reference wins or ties, and fail where it loses: " +
      std::to_string(arc_loses) + " of " + std::to_string(arc_ties_or_wins + arc_loses) +
      " conditions on the STJ direction.");
  render_summary_table(ctx, s, "axis-methods summary (key columns).");
}

}  // namespace arcid::reports
