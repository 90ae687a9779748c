// Report section of benchmarks (build/bin/arcid-bench --report_dir=DIR, bench/arcid_bench.cpp):
// CPU time per fit of every fitter by input size, the 2D fits as multiples of the one-pass
// moments kernel, the Monte Carlo runner's thread scaling and the geometric fits' iterations.
#include <cmath>
#include <map>
#include <set>

#include "sections.hpp"

namespace arcid::reports {
namespace {

struct Cell {
  double ns;
  double ratio;  // to moments/<N>, NaN when not related to it
};

// One table per benchmark family: rows are the name between the family and N (method, or
// method/scenario), columns the sizes N, cells the CPU time per fit with the kernel ratio.
struct Pivot {
  std::map<std::string, std::map<long, Cell>> rows;
  std::set<long> sizes;
};

std::string format_ns(double ns) {
  if (ns >= 1e6) return fmt(ns * 1e-6) + " ms";
  if (ns >= 1e3) return fmt(ns * 1e-3) + " µs";
  return fmt(ns) + " ns";
}

void render_pivot(const SectionContext& ctx, const Pivot& p, const std::string& first_column,
                  const std::string& caption) {
  if (p.rows.empty()) return;
  std::vector<std::string> header{first_column};
  for (const long n : p.sizes) header.push_back("N = " + std::to_string(n));
  std::vector<std::vector<std::string>> rows;
  for (const auto& [label, cells] : p.rows) {
    std::vector<std::string> row{label};
    for (const long n : p.sizes) {
      const auto it = cells.find(n);
      if (it == cells.end()) {
        row.emplace_back("—");
        continue;
      }
      std::string text = format_ns(it->second.ns);
      if (!std::isnan(it->second.ratio)) text += " (" + fmt(it->second.ratio) + "×)";
      row.push_back(text);
    }
    rows.push_back(row);
  }
  ctx.doc.table(header, rows, caption);
}

}  // namespace

void render_benchmarks(const SectionContext& ctx) {
  const Table summary = Table::read(ctx.dir / "summary.csv");
  std::map<std::string, Pivot> families;  // circle2/arc60, circle2/full, plane, circle3, moments
  std::vector<std::vector<std::string>> unsized;
  for (std::size_t r = 0; r < summary.rows(); ++r) {
    const std::string& name = summary.at(r, "benchmark");
    const double ns = summary.number(r, "cpu_ns_per_fit");
    const std::size_t first = name.find('/');
    const std::size_t last = name.rfind('/');
    const std::string tail = name.substr(last + 1);
    if (first == std::string::npos || tail.empty() ||
        tail.find_first_not_of("0123456789") != std::string::npos) {
      unsized.push_back({name, format_ns(ns)});
      continue;
    }
    std::string family = name.substr(0, first);
    std::string label = first == last ? family : name.substr(first + 1, last - first - 1);
    const std::size_t scenario = label.rfind('/');
    if (family == "circle2" && scenario != std::string::npos) {  // circle2/<m>/<scenario>/<N>
      family.append(1, '/').append(label, scenario + 1, std::string::npos);
      label.resize(scenario);
    }
    Pivot& p = families[family];
    const long n = std::stol(tail);
    p.rows[label][n] = {ns, summary.number(r, "ratio_to_moments")};
    p.sizes.insert(n);
  }
  ctx.doc.paragraph("Command: " + ctx.manifest.value("command", std::string("arcid-bench")) +
                    ". Load average (1, 5, 15 min) before the run: " +
                    ctx.manifest.value("load_average_before", std::string("?")) +
                    ", after: " + ctx.manifest.value("load_average_after", std::string("?")) +
                    ". CPU time of the benchmark thread per fit (medians when repeated); in "
                    "brackets the multiple of the moments kernel at the same N, the figure of "
                    "merit of the algebraic fits (goals: ≤ 1.5× at N ≥ 10⁴, ≤ 3× + 150 ns at "
                    "N = 20; docs/benchmarks.md).");
  const std::map<std::string, std::string> captions{
      {"moments", "The reference kernel: one pass accumulating the centred moments."},
      {"circle2/arc60", "2D circle fits on a 60° arc, σ = 0.06 R."},
      {"circle2/full", "2D circle fits on the full circle, σ = 0.01 R."},
      {"plane", "Plane fits on a 60° arc in space, σ = 0.06 R."},
      {"circle3", "3D circle fits (svd plane) on the same arc."}};
  for (const auto& [family, p] : families) {
    const auto it = captions.find(family);
    render_pivot(ctx, p, family == "moments" ? "benchmark" : "method",
                 it != captions.end() ? it->second : family);
  }
  if (!unsized.empty()) {
    ctx.doc.table({"benchmark", "CPU time per call"}, unsized,
                  "identify/ankle: identify_two_axes on the simulated ankle protocol (66 + 41 "
                  "points, σ = 0.04 mm, svd + geometric3d, with covariance propagation).");
  }
  ctx.summary = {
      "CPU time per fit of every fitter by input size, as multiples of a one-pass "
      "moments kernel, and the Monte Carlo runner's thread scaling.",
      "Load average before the run: " +
          ctx.manifest.value("load_average_before", std::string("not recorded")) +
          " (timings on a busy machine are upper bounds).",
      "New: the seed reports no timings, only that the Riemann fit was fast."};
  if (std::filesystem::exists(ctx.dir / "mc.csv")) {
    const Table mc = Table::read(ctx.dir / "mc.csv");
    std::vector<std::vector<std::string>> rows;
    const double wall1 = mc.rows() > 0 ? mc.number(0, "fits_per_second_wall") : 0.0;
    const double cpu1 = mc.rows() > 0 ? mc.number(0, "fits_per_cpu_second") : 0.0;
    for (std::size_t r = 0; r < mc.rows(); ++r) {
      const double wall = mc.number(r, "fits_per_second_wall");
      const double cpu = mc.number(r, "fits_per_cpu_second");
      rows.push_back(
          {mc.at(r, "benchmark"), fmt(wall, 4), fmt(wall / wall1), fmt(cpu, 4), fmt(cpu / cpu1)});
    }
    ctx.doc.table({"Monte Carlo runner", "fits/s (wall)", "× 1 thread (wall)",
                   "fits per CPU-second", "CPU efficiency vs 1 thread"},
                  rows,
                  "The fitter-comparison workload through run_trials (goal: 2 threads ≥ 1.8× one "
                  "thread in wall time, which needs two idle cores).");
  }
  if (std::filesystem::exists(ctx.dir / "iterations.csv")) {
    const Table it = Table::read(ctx.dir / "iterations.csv");
    std::vector<std::vector<std::string>> rows;
    for (std::size_t r = 0; r < it.rows(); ++r) {
      rows.push_back({it.at(r, "method"), it.at(r, "n"), it.at(r, "median_iterations"),
                      it.at(r, "max_iterations")});
    }
    ctx.doc.table({"geometric fit", "N", "median iterations", "max"}, rows,
                  "Iterations over 201 seeded 60° arcs (σ = 0.06, Hyper start; goal: median ≤ "
                  "10).");
  }
}

}  // namespace arcid::reports
