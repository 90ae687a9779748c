#include "findings.hpp"

#include <algorithm>
#include <cmath>

#include "sections.hpp"

namespace arcid::reports {
namespace {

double distance(const MethodValue& m, double target) { return std::abs(m.value - target); }

// The failure rate's binomial standard error, smoothed as summary.csv's se_failure_rate.
double failure_se(const MethodValue& m) {
  if (m.trials <= 0) return std::nan("");
  const double failures = m.failure_rate * m.trials;
  const double p = (failures + 0.5) / (m.trials + 1.0);
  return std::sqrt(p * (1.0 - p) / m.trials);
}

std::string with_unit(const std::string& text, const std::string& unit) {
  return unit.empty() ? text : text + " " + unit;
}

std::string percent(double rate) { return fmt(100.0 * rate, 3) + " %"; }

}  // namespace

Comparison compare(const MethodValue& a, const MethodValue& b, double target) {
  Comparison c;
  c.target = target;
  const double da = distance(a, target), db = distance(b, target);
  const bool a_better = da <= db;
  c.better = a_better ? a : b;
  c.worse = a_better ? b : a;
  const double d_better = std::min(da, db), d_worse = std::max(da, db);
  if (std::isinf(d_worse)) {
    // The worse median is undefined (half or more of its trials failed): the methods differ
    // when their failure rates do, by the same two-standard-error rule.
    c.difference = c.worse.failure_rate - c.better.failure_rate;
    c.se_difference = std::hypot(failure_se(c.better), failure_se(c.worse));
    c.distinguishable = !std::isinf(d_better) && c.difference >= 2.0 * c.se_difference;
    return c;
  }
  c.difference = d_worse - d_better;
  c.se_difference = std::hypot(c.better.se, c.worse.se);
  if (std::isnan(c.se_difference) || std::isinf(c.se_difference)) {
    c.distinguishable = false;
    return c;
  }
  c.distinguishable = c.difference > 0.0 && c.difference >= 2.0 * c.se_difference;
  if (!c.distinguishable && c.difference > 0.0) {
    const double n = std::max(a.trials, b.trials);
    const double ratio = 2.0 * c.se_difference / c.difference;
    c.trials_to_settle = static_cast<long long>(std::ceil(n * ratio * ratio));
  }
  return c;
}

std::string describe(const MethodValue& m, const std::string& unit) {
  std::string value;
  if (std::isinf(m.value)) {
    value = "undefined: half or more failed";
  } else {
    value = with_unit(fmt_se(m.value, m.se), unit);
  }
  return m.method + " (" + value + "; " + percent(m.failure_rate) + " failed)";
}

std::string describe(const Comparison& c, const std::string& unit, bool ratio) {
  const std::string pair = describe(c.better, unit) + " vs " + describe(c.worse, unit);
  const int n = std::max(c.better.trials, c.worse.trials);
  if (std::isinf(c.worse.value)) {
    const std::string rates =
        "failure rates differ by " + percent(c.difference) + " ± " + percent(c.se_difference);
    return pair + (c.distinguishable
                       ? ": " + rates
                       : ": indistinguishable at " + std::to_string(n) + " trials (" + rates + ")");
  }
  const std::string diff =
      "difference " +
      with_unit(fmt(c.difference) +
                    (std::isnan(c.se_difference) ? std::string() : " ± " + fmt(c.se_difference, 2)),
                unit);
  if (!c.distinguishable) {
    std::string text = pair + ": indistinguishable at " + std::to_string(n) + " trials";
    if (c.difference == 0.0) return text + " (equal values)";
    text += " (" + diff;
    if (c.trials_to_settle > 100LL * n) {
      text += "; too small to settle with a practical trial count";
    } else if (c.trials_to_settle > 0) {
      text += "; about " + std::to_string(c.trials_to_settle) + " trials would settle it";
    }
    return text + ")";
  }
  std::string text = pair + ": ";
  const double low = std::abs(c.better.value), high = std::abs(c.worse.value);
  if (ratio && low > 0.0 && std::signbit(c.better.value) == std::signbit(c.worse.value)) {
    text += fmt(high / low) + "× (";
  } else {
    text += "(";
  }
  return text + diff + ", " + fmt(c.difference / c.se_difference, 2) + " SE)";
}

std::vector<MethodValue> values(const Table& summary, const std::string& scenario,
                                const Metric& metric) {
  std::vector<MethodValue> out;
  if (!summary.has(metric.column)) return out;
  const bool se = !metric.se_column.empty() && summary.has(metric.se_column);
  for (const auto r : summary.where("scenario", scenario)) {
    const double v = summary.number(r, metric.column);
    if (std::isnan(v)) continue;
    out.push_back({summary.at(r, "method"), v, se ? summary.number(r, metric.se_column) : NAN,
                   summary.number(r, "failure_rate"),
                   static_cast<int>(summary.number(r, "trials"))});
  }
  return out;
}

std::vector<std::string> every_metric_findings(const Table& summary, const std::string& scenario,
                                               const std::vector<Metric>& metrics) {
  struct Line {
    double spread;
    std::string metric, text;
  };
  std::vector<Line> lines;
  for (const Metric& metric : metrics) {
    auto vals = values(summary, scenario, metric);
    if (vals.size() < 2) continue;
    std::stable_sort(vals.begin(), vals.end(), [&](const MethodValue& x, const MethodValue& y) {
      return distance(x, metric.target) < distance(y, metric.target);
    });
    const MethodValue& best = vals.front();
    std::vector<std::string> tied;
    for (std::size_t k = 1; k < vals.size(); ++k) {
      if (!compare(best, vals[k], metric.target).distinguishable) {
        tied.push_back(vals[k].method + " (" + percent(vals[k].failure_rate) + " failed)");
      }
    }
    const std::string best_is = metric.target != 0.0 ? "closest to " + fmt(metric.target)
                                : metric.is_signed   ? std::string("closest to 0")
                                                     : std::string("lowest");
    std::string text = metric.label + ": " + best_is + ": " + describe(best, metric.unit);
    if (tied.empty()) {
      text += ", ahead of every other method by more than 2 SE";
    } else if (tied.size() + 1 == vals.size()) {
      text += "; every method is indistinguishable from it at " + std::to_string(best.trials) +
              " trials";
    } else {
      std::string names;
      for (std::size_t k = 0; k < tied.size(); ++k) names += (k ? ", " : "") + tied[k];
      text += "; indistinguishable from it at " + std::to_string(best.trials) + " trials: " + names;
    }
    const Comparison widest = compare(best, vals.back(), metric.target);
    text += ". Largest difference: " + describe(widest, metric.unit, !metric.is_signed) + ".";
    // How far apart the extremes are, as the worst value over the best (not for a signed
    // error, whose best is near 0, nor for a difference within 2 SE).
    const double low = std::abs(best.value), high = std::abs(vals.back().value);
    const double spread =
        widest.distinguishable && !metric.is_signed ? (low > 0 ? high / low : INFINITY) : 1.0;
    lines.push_back({spread, metric.label, text});
  }
  std::vector<std::string> out;
  for (const auto& l : lines) out.push_back(l.text);
  std::vector<Line> ranked = lines;
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const Line& x, const Line& y) { return x.spread > y.spread; });
  std::string summary_line =
      "Where the methods differ most (worst over best value, differences of at least 2 SE "
      "only): ";
  int listed = 0;
  for (const auto& l : ranked) {
    if (l.spread <= 1.0 || listed == 3) break;
    summary_line += (listed++ ? "; " : "") + l.metric + " " +
                    (std::isinf(l.spread) ? std::string("(best is 0)") : fmt(l.spread) + "×");
  }
  if (listed == 0) summary_line += "nowhere: every difference is within 2 SE at this trial count";
  out.insert(out.begin(), summary_line + ".");
  return out;
}

std::optional<std::string> check_claim(const Table& summary, const std::string& scenario,
                                       const SeedClaim& claim) {
  const auto vals = values(summary, scenario, claim.metric);
  const auto find = [&](const std::string& name) -> const MethodValue* {
    for (const auto& v : vals) {
      if (v.method == name) return &v;
    }
    return nullptr;
  };
  const MethodValue* a = find(claim.a);
  const MethodValue* b = find(claim.b);
  if (a == nullptr || b == nullptr) return std::nullopt;
  const Comparison c = compare(*a, *b, claim.metric.target);
  std::string verdict;
  if (c.distinguishable) {
    verdict = c.better.method == claim.a ? "holds" : "does not hold";
  } else if (claim.at_least_as_good) {
    verdict = "holds at this trial count (no difference of 2 SE)";
  } else {
    verdict = "not settled at " + std::to_string(std::max(a->trials, b->trials)) + " trials";
  }
  return "Seed: " + claim.claim + " — " + verdict + " (" + claim.metric.label + ": " +
         describe(c, claim.metric.unit, !claim.metric.is_signed) + ").";
}

}  // namespace arcid::reports
