// Report section of adversarial: the method × case → outcome tables of the adversarial corpus
// (one per family), the documented exceptions, and every expectation a method missed.
#include <algorithm>
#include <map>

#include "sections.hpp"

namespace arcid::reports {
namespace {

std::string short_status(const std::string& status) {
  static const std::map<std::string, std::string> names{{"ok", "ok"},
                                                        {"max_iterations", "cap"},
                                                        {"too_few_points", "few"},
                                                        {"non_finite_input", "nonfinite"},
                                                        {"degenerate_input", "degen"},
                                                        {"numerical_failure", "numfail"},
                                                        {"not_run", "not run"}};
  const auto it = names.find(status);
  return it != names.end() ? it->second : status;
}

// "ok" = ok and correct; "ok~" = ok but outside the case's tolerance (allowed by the method's
// documented exception); a leading "✗" = the expectation is not met.
std::string cell(const Table& t, std::size_t r) {
  std::string s = short_status(t.at(r, "status"));
  if (t.at(r, "status") == "ok" && t.at(r, "checked") == "1" && t.at(r, "correct") != "1") s += "~";
  if (t.at(r, "finite") != "1") s += " (non-finite)";
  return t.at(r, "pass") == "1" ? s : "✗ " + s;
}

void family_table(const SectionContext& ctx, const Table& t, const std::string& family,
                  const std::string& caption) {
  std::vector<std::string> methods, cases;
  std::map<std::pair<std::string, std::string>, std::size_t> at;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    if (t.at(r, "family") != family) continue;
    const std::string& m = t.at(r, "method");
    const std::string& c = t.at(r, "case");
    if (std::find(methods.begin(), methods.end(), m) == methods.end()) methods.push_back(m);
    if (std::find(cases.begin(), cases.end(), c) == cases.end()) cases.push_back(c);
    at[{c, m}] = r;
  }
  if (cases.empty()) return;
  std::vector<std::string> header{"case", "points"};
  header.insert(header.end(), methods.begin(), methods.end());
  std::vector<std::vector<std::string>> rows;
  for (const auto& c : cases) {
    std::vector<std::string> row{c, t.at(at.begin()->second, "points")};
    for (const auto& m : methods) {
      const auto it = at.find({c, m});
      if (it == at.end()) {
        row.emplace_back("—");
        continue;
      }
      if (m == methods.front()) row[1] = t.at(it->second, "points");
      row.push_back(cell(t, it->second));
    }
    rows.push_back(std::move(row));
  }
  ctx.doc.table(header, rows, caption);
}

}  // namespace

void render_adversarial(const SectionContext& ctx) {
  const Table t = Table::read(ctx.dir / "adversarial.csv");
  ctx.doc.paragraph(
      "Every registered method on every case of the adversarial corpus "
      "(experiments/include/arcid/experiments/adversarial_corpus.hpp; docs/adversarial.md). A cell "
      "is the status the "
      "method returned: ok (and within the case's tolerance of the truth), ok~ (ok but not "
      "within it, which the method's documented exception allows), cap (max_iterations), few "
      "(too_few_points), nonfinite, degen (degenerate_input), numfail (numerical_failure). "
      "✗ marks a missed expectation. 3D circle methods run on the svd plane.");
  family_table(ctx, t, "circle2", "2D circle fitters × cases.");
  family_table(ctx, t, "plane", "Plane fitters × cases (2D cases embedded in a tilted plane).");
  family_table(ctx, t, "circle3", "3D circle fitters × cases (on the svd plane).");
  family_table(ctx, t, "axis",
               "Joint-axis methods × cases (docs/axis-methods.md; points = frames × markers).");
  // One bullet per (family, case, expectation, why); the methods are named when the expectation
  // is an exception that not every method of the family on that case shares.
  std::vector<std::string> misses, keys;
  std::map<std::string, std::vector<std::string>> methods_of;
  std::map<std::string, std::size_t> family_case_count;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const std::string key = t.at(r, "family") + " · " + t.at(r, "case") + " → " +
                            t.at(r, "expected") + ": " + t.at(r, "why");
    if (t.at(r, "pass") != "1") {
      misses.push_back(t.at(r, "family") + " " + t.at(r, "method") + " on " + t.at(r, "case") +
                       ": expected " + t.at(r, "expected") + ", " + t.at(r, "reason") + " (" +
                       t.at(r, "message") + ")");
    }
    if (methods_of.find(key) == methods_of.end()) keys.push_back(key);
    methods_of[key].push_back(t.at(r, "method"));
    ++family_case_count[t.at(r, "family") + "/" + t.at(r, "case")];
  }
  std::vector<std::string> exceptions;
  for (const auto& key : keys) {
    const auto& ms = methods_of[key];
    std::string line = key;
    bool all = false;
    for (const auto& [fc, count] : family_case_count) {
      const auto slash = fc.find('/');
      if (key.starts_with(fc.substr(0, slash) + " · " + fc.substr(slash + 1) + " → ")) {
        all = ms.size() == count;
      }
    }
    if (!all) {
      line += " (";
      for (std::size_t i = 0; i < ms.size(); ++i) line += (i ? ", " : "") + ms[i];
      line += ")";
    }
    exceptions.push_back(line);
  }
  ctx.doc.heading(3, "Expected outcomes and why");
  ctx.doc.bullets(exceptions);
  std::vector<std::vector<std::string>> times;
  for (const std::size_t r : t.where("case", "large_n")) {
    times.push_back({t.at(r, "family"), t.at(r, "method"), t.at(r, "points"),
                     fmt(t.number(r, "wall_time_s"), 3), t.at(r, "iterations")});
  }
  if (!times.empty()) {
    ctx.doc.table({"family", "method", "points", "wall time (s)", "iterations"}, times,
                  "One fit of the large case (wall time of a single run, loaded machine).");
  }
  ctx.doc.heading(3, "Finding");
  if (misses.empty()) {
    ctx.doc.paragraph("Every method meets every case's expectation (" + std::to_string(t.rows()) +
                      " method × case pairs).");
  } else {
    ctx.doc.paragraph(std::to_string(misses.size()) + " of " + std::to_string(t.rows()) +
                      " method × case pairs miss their expectation:");
    ctx.doc.bullets(misses);
  }
  ctx.summary = {
      "Every 2D circle, plane and 3D circle method on inputs chosen to break it: empty, "
      "non-finite, coincident, collinear, extreme and tiny-arc point sets.",
      "A method passes a case when it returns the expected status (and, when ok, an "
      "answer within the case's tolerance); never a crash, a hang or a silent NaN.",
      misses.empty() ? "Every method meets every expectation (" + std::to_string(t.rows()) +
                           " method × case pairs)."
                     : std::to_string(misses.size()) + " of " + std::to_string(t.rows()) +
                           " method × case pairs miss their expectation (listed below)."};
}

}  // namespace arcid::reports
