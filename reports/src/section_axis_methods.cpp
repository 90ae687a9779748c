// Report section of axis-methods: when is the arc method good enough?
#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "findings.hpp"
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

Metric metric(const std::string& name, const std::string& label, const std::string& unit) {
  return {"median_" + name, "se_median_" + name, label, unit};
}

// Where the arc reference stands against the best method of a condition on one metric.
struct ArcStanding {
  std::optional<MethodValue> best, arc;
  std::optional<Comparison> comparison;  // arc vs best, absent when the arc is the best
};

// Equal information: the methods given only the digitized point P8, as the arc method is (the
// arc pipelines and the /P8 variants); the others use their natural information (a foot plate).
bool uses_only_p8(const std::string& method) {
  return method.starts_with("arc:") || method.ends_with("/P8");
}

// Among every method (natural information), or only those of equal information.
ArcStanding standing(const Table& s, const std::string& scenario, const Metric& m,
                     bool equal_information = false) {
  const std::vector<MethodValue> v = values(s, scenario, m);
  ArcStanding out;
  for (const MethodValue& x : v) {
    if (equal_information && !uses_only_p8(x.method)) continue;
    if (x.method == kArc) out.arc = x;
    if (!out.best || x.value < out.best->value ||
        (x.value == out.best->value && x.failure_rate < out.best->failure_rate)) {
      out.best = x;
    }
  }
  if (out.best && out.arc && out.best->method != kArc)
    out.comparison = compare(*out.arc, *out.best);
  return out;
}

// One cell of the finding table: the best method, and the arc reference beside it, decided by
// the two-standard-error rule (ties are said to be ties).
std::string verdict(const ArcStanding& a, const std::string& unit) {
  if (!a.best) return "—";
  if (!a.comparison) return describe(*a.best, unit) + ": the arc method is best";
  return "best " + describe(*a.comparison, unit);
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

// att and sara agree by construction (docs/axis-methods.md): the note gives their largest
// difference over the cells, so a table that lists both is not read as two independent results.
std::string sara_att_note(const Table& s, const Metric& m) {
  double largest = 0.0;
  int cells = 0;
  for (const auto& scenario : s.distinct("scenario")) {
    std::optional<double> sara, att;
    for (const MethodValue& x : values(s, scenario, m)) {
      if (x.method == "sara") sara = x.value;
      if (x.method == "att") att = x.value;
    }
    if (!sara || !att) continue;
    ++cells;
    if (*sara == *att) continue;
    const double d = std::abs(*sara - *att) / std::abs(*sara);
    if (std::isfinite(d)) largest = std::max(largest, d);
  }
  if (cells == 0) return "";
  std::ostringstream o;
  o << "att and sara are one estimator: att's rows are sara's multiplied per frame by the "
       "orthogonal R1ᵀ (the shank's rotation), which changes no residual norm, so both give the "
       "same axis for any poses, with or without shank motion. Over the "
    << cells << " cells their median " << m.label << " errors differ by at most " << largest
    << " (relative).";
  return o.str();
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

  // The three-line summary: in how many conditions the arc reference is best, tied or beaten.
  const Metric stj = metric("axis_angle_deg", "STJ direction", "°");
  // In how many conditions the arc reference is best or tied, among every method or only those
  // of equal information, and where it loses most.
  struct Tally {
    int holds = 0, loses = 0;
    std::string worst;
    double worst_ratio = 0.0;
    [[nodiscard]] std::string text() const {
      return std::to_string(holds) + " of " + std::to_string(holds + loses) + " conditions";
    }
  };
  const auto tally_of = [&](bool equal) {
    Tally t;
    for (const Cell& c : cells) {
      const ArcStanding a = standing(s, c.scenario, stj, equal);
      if (!a.arc) continue;
      if (!a.comparison || !a.comparison->distinguishable || a.comparison->better.method == kArc) {
        ++t.holds;
        continue;
      }
      ++t.loses;
      const double ratio = a.arc->value / a.best->value;
      if (ratio > t.worst_ratio) {
        t.worst_ratio = ratio;
        t.worst = describe_cell(c) + " (" + describe(*a.comparison, stj.unit) + ")";
      }
    }
    return t;
  };
  const Tally natural = tally_of(false), equal = tally_of(true);
  const int arc_loses = natural.loses;
  const std::string tally = natural.text();
  ctx.summary = {
      "Every axis method sees the same simulated subjects, trials and noise draws; the arc "
      "method fits the digitized point P8, the marker methods P8 alone (/P8, equal "
      "information) or a 4-marker foot plate (/plate, natural information).",
      std::string(kArc) + " is best or indistinguishable from the best on the STJ direction in " +
          tally + " against every method, and in " + equal.text() +
          " against the methods given P8 alone.",
      arc_loses > 0 ? "It loses most at " + natural.worst + "."
                    : "No condition shows it beaten by two standard errors."};

  ctx.doc.paragraph(
      "Medians count a failed trial as an infinite error; methods whose medians differ by less "
      "than two standard errors of the difference are called indistinguishable at the trial "
      "count (docs/statistics.md).");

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

  const std::vector<Metric> columns{stj, metric("axis_distance", "STJ position", "mm"),
                                    metric("uaj_angle_deg", "UAJ direction", "°"),
                                    metric("a_error", "D-H a", "mm")};
  for (const bool equal : {false, true}) {
    ctx.doc.heading(3, equal ? "Finding: equal information (P8 only), best method per condition"
                             : "Finding: natural information, best method per condition");
    std::vector<std::vector<std::string>> rows;
    for (const Cell& c : cells) {
      std::vector<std::string> row{describe_cell(c)};
      for (const Metric& m : columns) {
        row.push_back(verdict(standing(s, c.scenario, m, equal), m.unit));
      }
      rows.push_back(std::move(row));
    }
    ctx.doc.table(
        {"condition", "STJ direction", "STJ position", "UAJ direction", "D-H a"}, rows,
        std::string(equal ? "Equal information: only the methods given the digitized point P8 "
                            "alone, as the arc method is (the arc pipelines and gl, bcls, "
                            "geometric-axis on /P8)"
                          : "Natural information: every method with the markers it is designed "
                            "for (P8 for the arc pipelines and /P8, the 4-marker foot plate for "
                            "/plate, sara, att, mfha and two-axis)") +
            ". Per condition: the best method by median error and where the arc reference " + kArc +
            " stands (ties: under two standard errors of the difference). Full numbers in "
            "summary.csv.");
  }
  ctx.doc.paragraph(sara_att_note(s, stj));
  ctx.doc.bullets(
      {"Seed: the arc method is \"simple, accurate and robust\". Simple holds (one point, a "
       "plane and a circle per joint). Accurate and robust " +
       std::string(arc_loses == 0 ? "hold" : "do not hold in general") + ": " + kArc +
       " is best or indistinguishable from the best on the STJ direction in " + tally +
       " against every method (natural information" +
       (arc_loses > 0 ? ", beaten in " + std::to_string(arc_loses) : std::string()) + ") and in " +
       equal.text() + " against the methods given P8 alone (equal information" +
       (equal.loses > 0 ? ", beaten in " + std::to_string(equal.loses) : std::string()) +
       "); the two tables say where."});
  render_summary_table(ctx, s, "axis-methods summary (key columns).");
}

}  // namespace arcid::reports
