// The report's numbers against the fixture run they are rendered from. The report is rendered
// once from tests/reports/fixture through the public write_report; the test then reads only
// report.md and the fixture's CSV files: every table cell and every number of the findings
// checked here is recomputed from the CSVs in this file (its own CSV reader, its own medians'
// comparisons, ratios, differences and unit conversions), never through the report's code. A
// wrong column, a swapped row, a wrong rounding or a wrong unit changes a cell and fails.
//
// The rendering rules restated here (the contract of reports/src/sections.hpp): numbers in
// "%.3g" unless a table states more digits, "—" for NaN, "∞" for +inf, "v ± se" with the
// standard error in "%.2g" (just "v" when the SE is NaN or v infinite); a method named in a
// finding reads "name (v ± se unit; p % failed)"; two methods differ when their distances from
// the metric's target differ by at least 2·√(se_a² + se_b²).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "arcid/reports/report.hpp"
#include "csv_rows.hpp"

namespace {

using arcid::test::CsvRow;
namespace fs = std::filesystem;

const fs::path kFixture = ARCID_REPORT_FIXTURE;

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << "cannot read " << path;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<CsvRow> csv(const std::string& experiment, const std::string& file) {
  auto rows = arcid::test::parse_csv_rows(read_text(kFixture / experiment / file));
  EXPECT_FALSE(rows.empty()) << experiment << "/" << file;
  return rows;
}

// A cell as a number ("nan" and "inf" as the experiments write them; an empty cell is NaN).
double num(const CsvRow& row, const std::string& column) {
  const auto it = row.find(column);
  return it != row.end() && it->second.empty() ? std::nan("")
                                               : arcid::test::csv_number(row, column);
}

std::string cell(const CsvRow& row, const std::string& column) {
  const auto it = row.find(column);
  if (it == row.end()) ADD_FAILURE() << "no column " << column;
  return it == row.end() ? std::string() : it->second;
}

// The report's number format, restated rather than called: a test that formatted with the
// report's own fmt would pass whatever rounding fmt applied.
std::string g(double v, int digits = 3) {
  if (std::isnan(v)) return "—";
  if (std::isinf(v)) return v > 0 ? "∞" : "−∞";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::string pm(double v, double se) {
  if (std::isnan(se) || std::isinf(v)) return g(v);
  return g(v) + " ± " + g(se, 2);
}

std::string percent(double rate) { return g(100.0 * rate) + " %"; }

// ---- report.md, parsed ----

struct MdTable {
  std::string caption;  // the italic line before the table
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

struct MdSection {
  std::vector<std::string> summary;  // the quoted opening lines
  std::vector<std::string> bullets;
  std::vector<MdTable> tables;
};

std::vector<std::string> split_row(const std::string& line) {
  // "| a | b |": cells between the pipes (the report never puts a pipe inside a cell).
  std::vector<std::string> cells;
  std::size_t start = 1;
  for (std::size_t bar = line.find('|', start); bar != std::string::npos;
       bar = line.find('|', start)) {
    std::string c = line.substr(start, bar - start);
    const auto b = c.find_first_not_of(' ');
    const auto e = c.find_last_not_of(' ');
    cells.push_back(b == std::string::npos ? std::string() : c.substr(b, e - b + 1));
    start = bar + 1;
  }
  return cells;
}

// Sections keyed by the experiment name that closes their heading: "## Title (name)".
std::map<std::string, MdSection> parse_report(const std::string& md) {
  std::map<std::string, MdSection> out;
  MdSection* section = nullptr;
  std::string caption;
  std::istringstream in(md);
  std::string line;
  bool in_table = false;
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0) {
      const auto open = line.rfind('(');
      section = &out[line.substr(open + 1, line.size() - open - 2)];
      in_table = false;
      continue;
    }
    if (section == nullptr) continue;
    if (!line.empty() && line.front() == '|') {
      if (!in_table) {
        section->tables.push_back({caption, split_row(line), {}});
        in_table = true;
      } else if (line.rfind("|---", 0) != 0) {
        section->tables.back().rows.push_back(split_row(line));
      }
      continue;
    }
    in_table = false;
    if (line.size() > 2 && line.front() == '*' && line.back() == '*') {
      caption = line.substr(1, line.size() - 2);
    } else if (line.rfind("- ", 0) == 0) {
      section->bullets.push_back(line.substr(2));
    } else if (line.rfind("> ", 0) == 0) {
      section->summary.push_back(line.substr(2));
    }
  }
  return out;
}

class ReportRendering : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    out_ = new fs::path(fs::temp_directory_path() /
                        ("arcid_report_rendering_" + std::to_string(::getpid())));
    fs::remove_all(*out_);
    // Without gnuplot on the PATH the report omits its figures and nothing else: the numbers
    // under test are the same, and each test case (CTest runs each in its own process) renders
    // in ~0.1 s instead of the ~5 s that gnuplot takes for the figures.
    const char* path = std::getenv("PATH");
    const std::string saved = path ? path : "";
    ::setenv("PATH", "/nonexistent", 1);
    const auto files = arcid::reports::write_report(kFixture, *out_);
    ::setenv("PATH", saved.c_str(), 1);
    EXPECT_FALSE(files.figures);
    report_ = new std::map<std::string, MdSection>(parse_report(read_text(files.markdown)));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*out_);
    delete out_;
    delete report_;
  }

  static const MdSection& section(const std::string& name) {
    const auto it = report_->find(name);
    if (it == report_->end()) {
      ADD_FAILURE() << "no section " << name;
      static const MdSection empty;
      return empty;
    }
    return it->second;
  }

  // The table of `name` whose caption starts with `caption`.
  static const MdTable& table(const std::string& name, const std::string& caption) {
    for (const auto& t : section(name).tables) {
      if (t.caption.rfind(caption, 0) == 0) return t;
    }
    ADD_FAILURE() << name << ": no table captioned '" << caption << "...'";
    static const MdTable empty;
    return empty;
  }

  // The bullet of `name` that starts with `prefix` (exactly one).
  static std::string bullet(const std::string& name, const std::string& prefix) {
    std::vector<std::string> hits;
    for (const auto& b : section(name).bullets) {
      if (b.rfind(prefix, 0) == 0) hits.push_back(b);
    }
    EXPECT_EQ(hits.size(), 1u) << name << ": bullets starting '" << prefix << "'";
    return hits.empty() ? std::string() : hits.front();
  }

  static fs::path* out_;
  static std::map<std::string, MdSection>* report_;
};

fs::path* ReportRendering::out_ = nullptr;
std::map<std::string, MdSection>* ReportRendering::report_ = nullptr;

using CellRule = std::function<std::string(const CsvRow&)>;

// Every cell of `t` against its rule applied to the CSV row it renders, rows in order.
void expect_table(const MdTable& t, const std::vector<std::string>& header,
                  const std::vector<CsvRow>& rows, const std::vector<CellRule>& rules) {
  ASSERT_EQ(header.size(), rules.size());
  EXPECT_EQ(t.header, header) << t.caption;
  ASSERT_EQ(t.rows.size(), rows.size()) << t.caption;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    ASSERT_EQ(t.rows[r].size(), header.size()) << t.caption << ", row " << r;
    for (std::size_t c = 0; c < header.size(); ++c) {
      EXPECT_EQ(t.rows[r][c], rules[c](rows[r]))
          << t.caption << "\n  row " << r << " (" << t.rows[r][0] << "), column '" << header[c]
          << "'";
    }
  }
}

CellRule text(const std::string& column) {
  return [column](const CsvRow& r) { return cell(r, column); };
}
CellRule fixed(const std::string& column, int digits = 3, double scale = 1.0) {
  return [=](const CsvRow& r) { return g(scale * num(r, column), digits); };
}
CellRule with_se(const std::string& column) {
  return [column](const CsvRow& r) { return pm(num(r, column), num(r, "se_" + column)); };
}

std::vector<CsvRow> where(const std::vector<CsvRow>& rows, const std::string& column,
                          const std::string& value) {
  std::vector<CsvRow> out;
  std::copy_if(rows.begin(), rows.end(), std::back_inserter(out),
               [&](const CsvRow& r) { return cell(r, column) == value; });
  return out;
}

std::vector<std::string> distinct(const std::vector<CsvRow>& rows, const std::string& column) {
  std::vector<std::string> out;
  for (const auto& r : rows) {
    if (std::find(out.begin(), out.end(), cell(r, column)) == out.end()) {
      out.push_back(cell(r, column));
    }
  }
  return out;
}

// ---- comparisons of methods, recomputed ----

struct Value {
  std::string method;
  double v, se, failure_rate;
  int trials;
};

std::vector<Value> values(const std::vector<CsvRow>& summary, const std::string& scenario,
                          const std::string& column) {
  std::vector<Value> out;
  for (const auto& r : where(summary, "scenario", scenario)) {
    if (std::isnan(num(r, column))) continue;
    out.push_back({cell(r, "method"), num(r, column), num(r, "se_" + column),
                   num(r, "failure_rate"), static_cast<int>(num(r, "trials"))});
  }
  return out;
}

std::string named(const Value& m, const std::string& unit) {
  const std::string v = pm(m.v, m.se);
  return m.method + " (" + (unit.empty() ? v : v + " " + unit) + "; " + percent(m.failure_rate) +
         " failed)";
}

// The failure rate's standard error as summary.csv smooths it: p = (failures + ½)/(n + 1).
double failure_se(const Value& m) {
  const double p = (m.failure_rate * m.trials + 0.5) / (m.trials + 1.0);
  return std::sqrt(p * (1.0 - p) / m.trials);
}

// Two methods differ when their distances from the target differ by at least two SEs of the
// difference; an undefined (infinite) median is compared by the failure rates instead, and a
// NaN or infinite SE never separates two methods.
bool differ(const Value& a, const Value& b, double target) {
  const double da = std::abs(a.v - target), db = std::abs(b.v - target);
  if (std::isinf(std::max(da, db))) {
    if (std::isinf(std::min(da, db))) return false;
    return std::abs(a.failure_rate - b.failure_rate) >=
           2.0 * std::hypot(failure_se(a), failure_se(b));
  }
  const double d = std::abs(da - db), se = std::hypot(a.se, b.se);
  return std::isfinite(se) && d > 0 && d >= 2.0 * se;
}

// "better vs worse: …" for finite values, recomputed: the ratio of the worse to the better
// value, the difference of their distances from the target, its SE, and either the number of
// SEs or the trial count that would make the difference two SEs.
std::string comparison(const Value& better, const Value& worse, double target,
                       const std::string& unit, bool ratio) {
  const double d = std::abs(worse.v - target) - std::abs(better.v - target);
  const double se = std::hypot(better.se, worse.se);
  const auto u = [&](const std::string& s) { return unit.empty() ? s : s + " " + unit; };
  std::string text = named(better, unit) + " vs " + named(worse, unit) + ": ";
  const int n = std::max(better.trials, worse.trials);
  if (d > 0 && d >= 2.0 * se) {
    if (ratio && better.v != 0.0 && std::signbit(better.v) == std::signbit(worse.v)) {
      text += g(std::abs(worse.v) / std::abs(better.v)) + "× ";
    }
    return text + "(difference " + u(g(d) + " ± " + g(se, 2)) + ", " + g(d / se, 2) + " SE)";
  }
  text += "indistinguishable at " + std::to_string(n) + " trials";
  if (d == 0.0) return text + " (equal values)";
  const double settle = std::ceil(n * std::pow(2.0 * se / d, 2));
  text += " (difference " + u(g(d) + " ± " + g(se, 2));
  if (settle > 100.0 * n) {
    text += "; too small to settle with a practical trial count";
  } else {
    text += "; about " + std::to_string(static_cast<long long>(settle)) + " trials would settle it";
  }
  return text + ")";
}

// ---- fitter-comparison ----

TEST_F(ReportRendering, FitterComparisonTablesAreSummaryAndTimingColumns) {
  const auto summary = csv("fitter-comparison", "summary.csv");
  const auto timing = csv("fitter-comparison", "timing.csv");
  const auto microseconds = [&](const CsvRow& r) {
    for (const auto& t : timing) {
      if (cell(t, "scenario") == cell(r, "scenario") && cell(t, "method") == cell(r, "method")) {
        return g(num(t, "median_ns_per_fit") / 1000.0);
      }
    }
    return std::string("—");
  };
  const auto mse_kcr = [](const CsvRow& r) {
    return g(num(r, "mse_kcr_a_converged")) + " · " + g(num(r, "mse_kcr_b_converged")) + " · " +
           g(num(r, "mse_kcr_R_converged"));
  };
  const auto scenarios = distinct(summary, "scenario");
  ASSERT_EQ(scenarios.size(), 3u);
  for (const auto& scenario : scenarios) {
    const auto rows = where(summary, "scenario", scenario);
    const std::string n = cell(rows.front(), "n_points");
    expect_table(
        table("fitter-comparison", "N = " + n + " (" + cell(rows.front(), "trials") + " trials;"),
        {"method", "failure rate", "median centre distance", "(converged only)", "median abs ΔR",
         "mean ΔR (bias, converged)", "median q / 2.366", "mean q / 3 (converged)",
         "MSE/KCR of a · b · R (converged)", "mean iterations", "median time (µs)"},
        rows,
        {text("method"), with_se("failure_rate"), with_se("median_center_error"),
         fixed("median_center_error_converged"), with_se("median_radius_error"),
         with_se("bias_radius_converged"), with_se("q_median_ratio"),
         fixed("q_mean_ratio_converged"), mse_kcr, fixed("mean_iterations"), microseconds});
  }
}

TEST_F(ReportRendering, FitterComparisonTimingFindingRanksTheTimingFile) {
  const auto summary = csv("fitter-comparison", "summary.csv");
  const auto timing = csv("fitter-comparison", "timing.csv");
  for (const auto& scenario : distinct(timing, "scenario")) {
    auto rows = where(timing, "scenario", scenario);
    std::stable_sort(rows.begin(), rows.end(), [](const CsvRow& a, const CsvRow& b) {
      return num(a, "median_ns_per_fit") < num(b, "median_ns_per_fit");
    });
    const auto failed = [&](const std::string& method) {
      return percent(num(where(where(summary, "scenario", scenario), "method", method).at(0),
                         "failure_rate")) +
             " failed";
    };
    const auto riemann = std::find_if(
        rows.begin(), rows.end(), [](const CsvRow& r) { return cell(r, "method") == "riemann"; });
    ASSERT_NE(riemann, rows.end());
    const std::string n = cell(rows.front(), "n_points");
    const std::string expected =
        "fastest " + cell(rows.front(), "method") + " (" +
        g(num(rows.front(), "median_ns_per_fit") / 1000.0) + " µs; " +
        failed(cell(rows.front(), "method")) + "); Riemann ranks " +
        std::to_string(riemann - rows.begin() + 1) + " of " + std::to_string(rows.size()) + " (" +
        g(num(*riemann, "median_ns_per_fit") / 1000.0) + " µs; " + failed("riemann") + ").";
    const std::string line = bullet("fitter-comparison", "N = " + n + ", time per fit");
    EXPECT_NE(line.find(expected), std::string::npos) << line << "\n  expected: " << expected;
  }
}

struct MetricSpec {
  std::string column, label, unit;
  double target;
  bool is_signed;
};

// The metrics each section's findings compare (column, label as printed, unit, target, signed).
const std::vector<MetricSpec>& fitter_metrics() {
  static const std::vector<MetricSpec> m{
      {"failure_rate", "failure rate", "", 0.0, false},
      {"median_center_error", "median centre distance", "R", 0.0, false},
      {"median_radius_error", "median |R̂ − R|", "R", 0.0, false},
      {"q_median_ratio", "median q / 2.366", "", 1.0, false},
      {"bias_radius_converged", "radius bias (converged trials)", "R", 0.0, true},
      {"q_mean_ratio_converged", "mean q / 3 (converged trials)", "", 1.0, false},
      {"mse_kcr_a_converged", "MSE/KCR of a (converged trials)", "", 1.0, false},
      {"mse_kcr_b_converged", "MSE/KCR of b (converged trials)", "", 1.0, false},
      {"mse_kcr_R_converged", "MSE/KCR of R (converged trials)", "", 1.0, false}};
  return m;
}

const std::vector<MetricSpec>& identification_metrics() {
  static const std::vector<MetricSpec> m{
      {"failure_rate", "failure rate", "", 0.0, false},
      {"median_axis_angle_deg", "median STJ direction error", "°", 0.0, false},
      {"median_axis_distance", "median STJ position error", "mm", 0.0, false},
      {"median_uaj_angle_deg", "median UAJ direction error", "°", 0.0, false},
      {"median_uaj_distance", "median UAJ position error", "mm", 0.0, false},
      {"median_a_error", "median D-H a error", "mm", 0.0, false},
      {"median_uaj_stj_angle_error_deg", "median UAJ–STJ angle error", "°", 0.0, false},
      {"median_radius_error", "median STJ |R̂ − R|", "mm", 0.0, false},
      {"q_median_ratio", "median q / 5.348 (STJ circle)", "", 1.0, false}};
  return m;
}

// Per scenario and metric: the best method, the set of methods within 2 SE of it, and the
// comparison with the method farthest from the target, all recomputed from summary.csv; then the
// opening line that lists the three metrics whose extremes are farthest apart. `prefix` is how
// the section names the scenario at the start of each bullet.
void expect_metric_findings(const std::string& experiment, const std::vector<MetricSpec>& metrics,
                            const std::function<std::string(const std::string&)>& prefix,
                            const std::function<std::string(const std::string&)>& bullet) {
  const auto summary = csv(experiment, "summary.csv");
  for (const auto& scenario : distinct(summary, "scenario")) {
    const std::string at = prefix(scenario);
    struct Spread {
      double ratio;
      std::string label;
    };
    std::vector<Spread> spreads;
    for (const auto& m : metrics) {
      SCOPED_TRACE(experiment + ", " + scenario + ", " + m.label);
      auto vals = values(summary, scenario, m.column);
      ASSERT_GE(vals.size(), 2u);
      for (const auto& v : vals) ASSERT_TRUE(std::isfinite(v.v)) << m.column;  // fixture: no inf
      std::stable_sort(vals.begin(), vals.end(), [&](const Value& a, const Value& b) {
        return std::abs(a.v - m.target) < std::abs(b.v - m.target);
      });
      const Value& best = vals.front();
      const Value& worst = vals.back();
      const std::string line = bullet(at + m.label + ": ");
      const std::string best_is = m.target != 0.0 ? "closest to " + g(m.target)
                                  : m.is_signed   ? std::string("closest to 0")
                                                  : std::string("lowest");
      EXPECT_EQ(line.rfind(at + m.label + ": " + best_is + ": " + named(best, m.unit), 0), 0u)
          << line;
      // The methods the finding calls indistinguishable from the best, as a set.
      std::set<std::string> tied;
      for (std::size_t k = 1; k < vals.size(); ++k) {
        if (!differ(best, vals[k], m.target)) {
          tied.insert(vals[k].method + " (" + percent(vals[k].failure_rate) + " failed)");
        }
      }
      const std::string list_mark = " trials: ";
      const auto list_at = line.find(list_mark);
      const auto list_end = line.find(". Largest difference");
      ASSERT_NE(list_end, std::string::npos) << line;
      if (tied.size() + 1 == vals.size()) {
        EXPECT_NE(line.find("; every method is indistinguishable from it at " +
                            std::to_string(best.trials) + " trials."),
                  std::string::npos)
            << line;
      } else if (tied.empty()) {
        EXPECT_NE(line.find(", ahead of every other method by more than 2 SE"), std::string::npos)
            << line;
      } else {
        ASSERT_NE(list_at, std::string::npos) << line;
        const std::string names =
            line.substr(list_at + list_mark.size(), list_end - list_at - list_mark.size());
        std::set<std::string> listed;
        for (std::size_t k = 0; k < names.size();) {
          const auto close = names.find(')', k);
          listed.insert(names.substr(k, close + 1 - k));
          k = close + 3;  // past "), "
        }
        EXPECT_EQ(listed, tied) << line;
      }
      EXPECT_EQ(
          line.substr(list_end),
          ". Largest difference: " + comparison(best, worst, m.target, m.unit, !m.is_signed) + ".");
      if (differ(best, worst, m.target) && !m.is_signed) {
        const double ratio = best.v != 0.0 ? std::abs(worst.v) / std::abs(best.v) : INFINITY;
        if (ratio > 1.0) spreads.push_back({ratio, m.label});
      }
    }
    std::stable_sort(spreads.begin(), spreads.end(),
                     [](const Spread& a, const Spread& b) { return a.ratio > b.ratio; });
    std::string expected =
        at +
        "Where the methods differ most (worst over best value, differences of at least 2 SE "
        "only): ";
    for (std::size_t k = 0; k < spreads.size() && k < 3; ++k) {
      expected += (k ? "; " : "") + spreads[k].label + " " +
                  (std::isinf(spreads[k].ratio) ? "(best is 0)" : g(spreads[k].ratio) + "×");
    }
    if (spreads.empty()) expected += "nowhere: every difference is within 2 SE at this trial count";
    EXPECT_EQ(bullet(at + "Where"), expected + ".");
  }
}

TEST_F(ReportRendering, FitterComparisonMetricFindingsAreRecomputed) {
  const auto summary = csv("fitter-comparison", "summary.csv");
  expect_metric_findings(
      "fitter-comparison", fitter_metrics(),
      [&](const std::string& scenario) {
        return "N = " + cell(where(summary, "scenario", scenario).front(), "n_points") + ", ";
      },
      [](const std::string& start) { return bullet("fitter-comparison", start); });
}

TEST_F(ReportRendering, IdentificationMetricFindingsAreRecomputed) {
  for (const std::string name : {"identification-simulated", "identification-experimental"}) {
    expect_metric_findings(
        name, identification_metrics(), [](const std::string& scenario) { return scenario + ", "; },
        [&](const std::string& start) { return bullet(name, start); });
  }
}

// The seed's statements: each names its metric and the two methods; the comparison and the
// verdict are recomputed. The claimed method is the Riemann pipeline in every statement of both
// sections; "at least as accurate" holds unless the other method is ahead by 2 SE.
void expect_seed_claims(const std::string& experiment, const std::vector<MetricSpec>& metrics,
                        const std::vector<std::string>& bullets,
                        const std::function<std::string(const std::string&)>& scenario_of) {
  const auto summary = csv(experiment, "summary.csv");
  int checked = 0;
  for (const auto& line : bullets) {
    if (line.rfind("Seed: ", 0) != 0 || line.find(" — ") == std::string::npos) continue;
    SCOPED_TRACE(line);
    const MetricSpec* metric = nullptr;
    std::size_t at = std::string::npos;
    for (const auto& m : metrics) {
      const auto k = line.find(" (" + m.label + ": ");
      if (k != std::string::npos && (at == std::string::npos || k < at)) {
        metric = &m;
        at = k;
      }
    }
    ASSERT_NE(metric, nullptr);
    const std::size_t a_start = at + 2 + metric->label.size() + 2;
    const std::string first = line.substr(a_start, line.find(" (", a_start) - a_start);
    const auto vs = line.find(" vs ", a_start) + 4;
    const std::string second = line.substr(vs, line.find(" (", vs) - vs);
    const std::string scenario = scenario_of(line);
    const auto vals = values(summary, scenario, metric->column);
    const auto find = [&](const std::string& method) {
      const auto it = std::find_if(vals.begin(), vals.end(),
                                   [&](const Value& v) { return v.method == method; });
      EXPECT_NE(it, vals.end()) << method << " in " << scenario;
      return it == vals.end() ? Value{} : *it;
    };
    Value better = find(first), worse = find(second);
    if (std::abs(worse.v - metric->target) < std::abs(better.v - metric->target)) {
      std::swap(better, worse);
    }
    const bool claimed_first = better.method.find("riemann") != std::string::npos;
    const std::string& claimed = claimed_first ? better.method : worse.method;
    ASSERT_NE(claimed.find("riemann"), std::string::npos);
    const bool at_least = line.find("at least as accurate") != std::string::npos;
    const std::string verdict =
        differ(better, worse, metric->target)
            ? (better.method == claimed ? "holds" : "does not hold")
        : at_least
            ? "holds at this trial count (no difference of 2 SE)"
            : "not settled at " + std::to_string(std::max(better.trials, worse.trials)) + " trials";
    const std::string tail =
        " — " + verdict + " (" + metric->label + ": " +
        comparison(better, worse, metric->target, metric->unit, !metric->is_signed) + ").";
    EXPECT_EQ(line.substr(line.size() - std::min(line.size(), tail.size())), tail);
    ++checked;
  }
  EXPECT_GT(checked, 0) << experiment;
}

TEST_F(ReportRendering, SeedStatementsAreRecomputed) {
  const auto fc = csv("fitter-comparison", "summary.csv");
  const std::string last = distinct(fc, "scenario").back();
  expect_seed_claims("fitter-comparison", fitter_metrics(), section("fitter-comparison").bullets,
                     [&](const std::string&) { return last; });
  for (const std::string name : {"identification-simulated", "identification-experimental"}) {
    expect_seed_claims(name, identification_metrics(), section(name).bullets,
                       [](const std::string& line) {
                         const std::size_t from = std::string("Seed: ").size();
                         return line.substr(from, line.find(':', from) - from);
                       });
  }
}

// ---- noise-arc-sweep ----

TEST_F(ReportRendering, NoiseArcSweepBreakdownsAreCountedFromTheSummary) {
  const auto summary = csv("noise-arc-sweep", "summary.csv");
  const auto methods = distinct(summary, "method");
  int clean = 0;
  for (const auto& m : methods) {
    const auto rows = where(summary, "method", m);
    int bad = 0, undefined = 0;
    double worst_q = 0.0;
    std::string worst;
    for (const auto& r : rows) {
      const double q = num(r, "q_median_ratio"), f = num(r, "failure_rate");
      if (!std::isfinite(q)) ++undefined;
      if (q > 2.0 || f > 0.05) {  // the manifest's breakdown rule
        ++bad;
        if (q > worst_q) {
          worst_q = q;
          worst =
              cell(r, "scenario") + ", median q / 2.366 = " + g(q) + ", " + percent(f) + " failed";
        }
      }
    }
    clean += bad == 0;
    std::string expected = m + ": breaks down in " + std::to_string(bad) + " of " +
                           std::to_string(rows.size()) + " cells";
    if (undefined) {
      expected += " (" + std::to_string(undefined) + " with half or more of the fits failed)";
    }
    if (bad) expected += "; worst " + worst;
    EXPECT_EQ(bullet("noise-arc-sweep", m + ": breaks down"), expected);
  }
  const auto& opening = section("noise-arc-sweep").summary;
  EXPECT_TRUE(std::any_of(opening.begin(), opening.end(), [&](const std::string& s) {
    return s.rfind(std::to_string(clean) + " of " + std::to_string(methods.size()) + " methods ",
                   0) == 0;
  }));
}

TEST_F(ReportRendering, NoiseArcSweepTallyOfLeadersIsRecomputed) {
  const auto summary = csv("noise-arc-sweep", "summary.csv");
  const auto methods = distinct(summary, "method");
  const auto scenarios = distinct(summary, "scenario");
  std::map<std::string, int> leading;
  int decided = 0;
  for (const auto& scenario : scenarios) {
    const auto vals = values(summary, scenario, "q_median_ratio");
    if (vals.size() < 2) continue;
    const auto best = *std::min_element(
        vals.begin(), vals.end(),
        [](const Value& a, const Value& b) { return std::abs(a.v - 1.0) < std::abs(b.v - 1.0); });
    int tied = 0;
    for (const auto& v : vals) {
      if (v.method == best.method || !differ(best, v, 1.0)) {
        ++leading[v.method];
        ++tied;
      }
    }
    decided += tied == 1;
  }
  std::string expected =
      "Closest to the bound (median q / 2.366 nearest 1) or within 2 SE of the "
      "closest, over " +
      std::to_string(scenarios.size()) + " cells: ";
  for (std::size_t k = 0; k < methods.size(); ++k) {
    expected += (k ? ", " : "") + methods[k] + " " + std::to_string(leading[methods[k]]);
  }
  expected += ". A single method is ahead by more than 2 SE in " + std::to_string(decided) +
              " cells; in the others the trial count does not separate the leaders.";
  EXPECT_EQ(bullet("noise-arc-sweep", "Closest to the bound"), expected);
}

// ---- ankle-workspace, robot-design, mpi-scaling ----

TEST_F(ReportRendering, AnkleWorkspaceTablesAreTheWorkspaceRanges) {
  const auto ws = csv("ankle-workspace", "workspace.csv");
  const std::vector<CellRule> rules{
      text("quantity"),
      fixed("min", 4),
      fixed("seed_min", 4),
      [](const CsvRow& r) { return g(num(r, "min") - num(r, "seed_min"), 2); },
      fixed("max", 4),
      fixed("seed_max", 4),
      [](const CsvRow& r) { return g(num(r, "max") - num(r, "seed_max"), 2); }};
  const std::vector<std::string> header{"quantity", "min", "seed min", "Δ", "max", "seed max", "Δ"};
  const std::map<std::string, std::string> caption{{"table1", "Table 1:"},
                                                   {"table2", "Table 2:"},
                                                   {"table3", "Table 3:"},
                                                   {"axis_angles", "Angles between axes"}};
  for (const auto& [name, title] : caption) {
    const auto rows = where(ws, "table", name);
    expect_table(table("ankle-workspace", title), header, rows, rules);
    // The finding's largest difference: the largest |Δ| over min and max, in the table's unit.
    double worst = 0.0;
    for (const auto& r : rows) {
      worst = std::max({worst, std::abs(num(r, "min") - num(r, "seed_min")),
                        std::abs(num(r, "max") - num(r, "seed_max"))});
    }
    const std::string line = bullet("ankle-workspace", name + ": ");
    EXPECT_NE(line.find("largest difference from the seed " + g(worst) + " " +
                        cell(rows.front(), "unit")),
              std::string::npos)
        << line;
  }
}

TEST_F(ReportRendering, RobotDesignTablesAreTheDesignAndSingularityFiles) {
  expect_table(table("robot-design", "Design check"), {"mode", "quantity", "unit", "arcid", "seed"},
               csv("robot-design", "design.csv"),
               {text("mode"), text("quantity"), text("unit"), fixed("value", 4), fixed("seed", 4)});
  expect_table(table("robot-design", "Singular configurations"),
               {"D1 (cm)", "D2 (cm)", "det J_q changes sign", "min σ(J_q) (m)",
                "singular θdp at θie = 0 (°)"},
               csv("robot-design", "singularity.csv"),
               {fixed("d1_m", 3, 100.0), fixed("d2_m", 3, 100.0),
                [](const CsvRow& r) { return cell(r, "sign_change") == "1" ? "yes" : "no"; },
                fixed("min_sigma_m"), fixed("crossing_theta_dp_deg")});
}

TEST_F(ReportRendering, MpiScalingSpeedUpsAreAgainstTheFirstConfiguration) {
  const auto rows = csv("mpi-scaling", "scaling.csv");
  const double base = num(rows.front(), "wall_s");
  expect_table(table("mpi-scaling", "One noise-arc-sweep run"),
               {"configuration", "wall time (s)", "speed-up"}, rows,
               {text("configuration"), fixed("wall_s"),
                [base](const CsvRow& r) { return g(base / num(r, "wall_s")); }});
  std::string speedups = "Speed-up against 1 thread: ";
  for (std::size_t k = 1; k < rows.size(); ++k) {
    speedups += (k > 1 ? ", " : "") + cell(rows[k], "configuration") + " " +
                g(base / num(rows[k], "wall_s")) + "×";
  }
  const auto& opening = section("mpi-scaling").summary;
  EXPECT_TRUE(std::any_of(opening.begin(), opening.end(), [&](const std::string& s) {
    return s.rfind(speedups, 0) == 0;
  })) << speedups;
}

// ---- identification and observability ----

TEST_F(ReportRendering, IdentificationTablesAreTheSummaryColumns) {
  for (const std::string name : {"identification-simulated", "identification-experimental"}) {
    const auto summary = csv(name, "summary.csv");
    for (const auto& scenario : distinct(summary, "scenario")) {
      const auto rows = where(summary, "scenario", scenario);
      const auto& first = rows.front();
      expect_table(
          table(name, scenario + ": " + cell(first, "dp_points") + " DP + " +
                          cell(first, "ie_points") + " IE points, σ = " + cell(first, "sigma") +
                          " mm, " + cell(first, "trials") + " trials"),
          {"method", "failure rate", "STJ angle (°)", "STJ position (mm)", "UAJ angle (°)",
           "UAJ position (mm)", "a error (mm)", "UAJ–STJ angle err. (°)", "median q / 5.348"},
          rows,
          {text("method"), fixed("failure_rate"), with_se("median_axis_angle_deg"),
           with_se("median_axis_distance"), with_se("median_uaj_angle_deg"),
           with_se("median_uaj_distance"), with_se("median_a_error"),
           fixed("median_uaj_stj_angle_error_deg"), fixed("q_median_ratio")});
    }
  }
}

TEST_F(ReportRendering, ObservabilityTableIsTheIndicesAndTheGeometricFitsError) {
  auto rows = csv("observability", "observability.csv");
  rows.erase(std::remove_if(rows.begin(), rows.end(),
                            [](const CsvRow& r) { return cell(r, "jacobian") == "circle3"; }),
             rows.end());
  const auto summary = csv("observability", "summary.csv");
  const auto error = [&](const CsvRow& r) {
    if (cell(r, "jacobian") != "plane") return std::string();
    const auto s =
        where(where(summary, "scenario", cell(r, "pose_set")), "method", "svd+geometric3d");
    if (s.size() != 1) return std::string("no summary row");
    return with_se("median_axis_angle_deg")(s[0]) + " (" + percent(num(s[0], "failure_rate")) +
           " failed)";
  };
  expect_table(table("observability", "Observability of the identification Jacobians"),
               {"pose set", "Jacobian", "points", "rank", "O4 (seed's O)", "O1", "O2", "O3", "O5",
                "median STJ angle err. (°) of geometric3d, σ = 0.4 mm, all trials"},
               rows,
               {text("pose_set"), text("jacobian"), text("points"),
                [](const CsvRow& r) { return cell(r, "rank") + "/" + cell(r, "parameters"); },
                fixed("o4"), fixed("o1"), fixed("o2"), fixed("o3"), fixed("o5"), error});
}

// Ranks 1..n, tied values sharing the mean of their ranks.
std::vector<double> mid_ranks(const std::vector<double>& x) {
  std::vector<double> r(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    double below = 0, equal = 0;
    for (const double y : x) {
      below += y < x[i];
      equal += y == x[i];
    }
    r[i] = below + (equal + 1.0) / 2.0;
  }
  return r;
}

// Spearman's ρ: Pearson's correlation of the mid-ranks.
double spearman(const std::vector<double>& x, const std::vector<double>& y) {
  const auto rx = mid_ranks(x), ry = mid_ranks(y);
  const double mean = (static_cast<double>(x.size()) + 1.0) / 2.0;
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (rx[i] - mean) * (ry[i] - mean);
    sxx += (rx[i] - mean) * (rx[i] - mean);
    syy += (ry[i] - mean) * (ry[i] - mean);
  }
  return sxy / std::sqrt(sxx * syy);
}

TEST_F(ReportRendering, ObservabilityFindingsAreRecomputed) {
  const auto summary = csv("observability", "summary.csv");
  struct Set {
    std::string name;
    double o4;
    Value error;  // svd+geometric3d's median STJ angle error, named by the pose set
  };
  std::vector<Set> sets;
  for (const auto& r : where(csv("observability", "observability.csv"), "jacobian", "plane")) {
    const auto s =
        where(where(summary, "scenario", cell(r, "pose_set")), "method", "svd+geometric3d");
    ASSERT_EQ(s.size(), 1u) << cell(r, "pose_set");
    sets.push_back({cell(r, "pose_set"),
                    num(r, "o4"),
                    {cell(r, "pose_set"), num(s[0], "median_axis_angle_deg"),
                     num(s[0], "se_median_axis_angle_deg"), num(s[0], "failure_rate"),
                     static_cast<int>(num(s[0], "trials"))}});
  }
  ASSERT_GE(sets.size(), 3u);
  const Set& max_o4 = *std::max_element(sets.begin(), sets.end(),
                                        [](const Set& a, const Set& b) { return a.o4 < b.o4; });
  const Set& min_error = *std::min_element(
      sets.begin(), sets.end(), [](const Set& a, const Set& b) { return a.error.v < b.error.v; });
  std::vector<double> o4, error;
  for (const auto& x : sets) {
    o4.push_back(x.o4);
    error.push_back(x.error.v);
  }
  EXPECT_EQ(bullet("observability", "Largest O4"),
            "Largest O4 of the plane Jacobian: " + max_o4.name + " (" + g(max_o4.o4) +
                "); smallest median STJ angle error: " + min_error.name + " (" +
                g(min_error.error.v) +
                "°). Spearman rank correlation of O4 with the axis error "
                "over the " +
                std::to_string(sets.size()) + " pose sets: " + g(spearman(o4, error)) +
                " (−1: a larger O4 always gives a smaller error).");
  const auto named_set = [&](const std::string& name) {
    const auto it =
        std::find_if(sets.begin(), sets.end(), [&](const Set& x) { return x.name == name; });
    EXPECT_NE(it, sets.end()) << name;
    return *it;
  };
  const Set equal = named_set("equal_41_full"), clustered = named_set("clustered_ends_41");
  const std::string line = bullet("observability", "Equally spaced vs clustered");
  const bool equal_better = std::abs(equal.error.v) <= std::abs(clustered.error.v);
  const std::string expected =
      "Equally spaced vs clustered at the ends (41 points over the same range): O4 " + g(equal.o4) +
      " vs " + g(clustered.o4) + ", median axis error " + g(equal.error.v) + "° vs " +
      g(clustered.error.v) + "°. Axis errors: " +
      (equal_better ? comparison(equal.error, clustered.error, 0.0, "°", true)
                    : comparison(clustered.error, equal.error, 0.0, "°", true)) +
      ". ";
  EXPECT_EQ(line.substr(0, expected.size()), expected);
  if (clustered.o4 > equal.o4) {
    const auto rank =
        1 + std::count_if(sets.begin(), sets.end(), [&](const Set& x) { return x.o4 > equal.o4; });
    const std::string end = "Equal spacing ranks " + std::to_string(rank) + " of " +
                            std::to_string(sets.size()) + " by O4.";
    EXPECT_EQ(line.substr(line.size() - std::min(line.size(), end.size())), end);
  }
}

// ---- axis-methods: the generic summary table ----

// The summary table any study gets (scenario × method, key columns): a column the study does not
// write reads "—".
TEST_F(ReportRendering, AxisMethodsSummaryTableIsTheKeyColumns) {
  const auto summary = csv("axis-methods", "summary.csv");
  const auto opt = [](const CsvRow& r, const std::string& column) {
    return r.count(column) ? num(r, column) : std::nan("");
  };
  const auto opt_se = [&](const std::string& column) {
    return [=](const CsvRow& r) { return pm(opt(r, column), opt(r, "se_" + column)); };
  };
  expect_table(
      table("axis-methods", "axis-methods summary (key columns)"),
      {"scenario", "method", "failure rate", "median centre err.", "(converged only)",
       "median abs ΔR", "bias R (converged)", "median q/med χ²", "mean q/dof (converged)",
       "mean iter.", "median axis angle (°)", "median axis dist."},
      summary,
      {text("scenario"), text("method"), with_se("failure_rate"), with_se("median_center_error"),
       [=](const CsvRow& r) { return g(opt(r, "median_center_error_converged")); },
       with_se("median_radius_error"), opt_se("bias_radius_converged"), with_se("q_median_ratio"),
       opt_se("q_mean_ratio_converged"), fixed("mean_iterations"), with_se("median_axis_angle_deg"),
       with_se("median_axis_distance")});
}

// ---- benchmarks ----

// CPU time with the unit the size calls for.
std::string duration(double ns) {
  if (ns >= 1e6) return g(ns * 1e-6) + " ms";
  if (ns >= 1e3) return g(ns * 1e-3) + " µs";
  return g(ns) + " ns";
}

TEST_F(ReportRendering, BenchmarkTablesAreCpuTimesAndRatiosToTheMomentsKernel) {
  const auto summary = csv("benchmarks", "summary.csv");
  std::map<std::string, double> ns;
  for (const auto& r : summary) ns[cell(r, "benchmark")] = num(r, "cpu_ns_per_fit");
  // Each pivot table: its caption, first column, the benchmark behind (row label, N), and
  // whether its cells carry the multiple of moments/<N> (recomputed here from the two times).
  const struct {
    std::string caption, first, family, scenario;
    bool ratio;
  } pivots[] = {{"2D circle fits on a 60° arc", "method", "circle2", "/arc60", true},
                {"2D circle fits on the full circle", "method", "circle2", "/full", true},
                {"3D circle fits", "method", "circle3", "", false},
                {"The reference kernel", "benchmark", "moments", "", true},
                {"Plane fits", "method", "plane", "", false}};
  int cells = 0;
  for (const auto& p : pivots) {
    const MdTable& t = table("benchmarks", p.caption);
    ASSERT_GE(t.header.size(), 2u) << p.caption;
    EXPECT_EQ(t.header.front(), p.first);
    std::set<std::string> labels;  // every benchmark of the family has its row
    for (const auto& [name, v] : ns) {
      const auto slash = name.rfind('/');
      if (name.rfind(p.family + "/", 0) != 0) continue;
      if (slash == p.family.size()) {  // <family>/<N>: the family is the row
        labels.insert(p.family);
        continue;
      }
      std::string label = name.substr(p.family.size() + 1, slash - p.family.size() - 1);
      if (!p.scenario.empty()) {
        if (label.size() <= p.scenario.size() ||
            label.compare(label.size() - p.scenario.size(), p.scenario.size(), p.scenario) != 0) {
          continue;
        }
        label.resize(label.size() - p.scenario.size());
      }
      labels.insert(label);
    }
    ASSERT_EQ(t.rows.size(), labels.size()) << p.caption;
    for (const auto& row : t.rows) {
      EXPECT_TRUE(labels.count(row.front())) << p.caption << ": row " << row.front();
      for (std::size_t c = 1; c < t.header.size(); ++c) {
        const std::string n = t.header[c].substr(std::string("N = ").size());
        const std::string name = row.front() == p.family
                                     ? p.family + "/" + n
                                     : p.family + "/" + row.front() + p.scenario + "/" + n;
        ASSERT_TRUE(ns.count(name)) << name;
        std::string expected = duration(ns[name]);
        if (p.ratio) expected += " (" + g(ns[name] / ns["moments/" + n]) + "×)";
        EXPECT_EQ(row[c], expected) << p.caption << ": " << name;
        ++cells;
      }
    }
  }
  EXPECT_GT(cells, 0);
  expect_table(
      table("benchmarks", "identify/ankle"), {"benchmark", "CPU time per call"},
      where(summary, "benchmark", "identify/ankle"),
      {text("benchmark"), [](const CsvRow& r) { return duration(num(r, "cpu_ns_per_fit")); }});
  const auto mc = csv("benchmarks", "mc.csv");
  const double wall1 = num(mc.front(), "fits_per_second_wall");
  const double cpu1 = num(mc.front(), "fits_per_cpu_second");
  expect_table(table("benchmarks", "The fitter-comparison workload"),
               {"Monte Carlo runner", "fits/s (wall)", "× 1 thread (wall)", "fits per CPU-second",
                "CPU efficiency vs 1 thread"},
               mc,
               {text("benchmark"), fixed("fits_per_second_wall", 4),
                [=](const CsvRow& r) { return g(num(r, "fits_per_second_wall") / wall1); },
                fixed("fits_per_cpu_second", 4),
                [=](const CsvRow& r) { return g(num(r, "fits_per_cpu_second") / cpu1); }});
  expect_table(table("benchmarks", "Iterations over"),
               {"geometric fit", "N", "median iterations", "max"},
               csv("benchmarks", "iterations.csv"),
               {text("method"), text("n"), text("median_iterations"), text("max_iterations")});
}

}  // namespace
