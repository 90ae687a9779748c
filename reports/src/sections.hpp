// Internal: one renderer per experiment (reports/src/section_<stem>.cpp, built by the CMake
// glob), registered by one line of ARCID_REPORT_SECTIONS below. A renderer reads only the files
// in its experiment's output folder.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "document.hpp"
#include "table.hpp"

namespace arcid::reports {

struct SectionContext {
  std::filesystem::path dir;      // the experiment's output folder
  std::filesystem::path figures;  // the report's figures folder
  nlohmann::json manifest;
  Document& doc;
  // Three lines that open the section, readable without the tables: what was done, what was
  // found, and whether the dissertation's statement holds (set by the renderer).
  std::vector<std::string>& summary;
};

// Compact number formatting for tables ("%.3g", "—" for NaN, "∞" for +inf: a statistic that
// failures, counted as infinite errors, make unbounded).
std::string fmt(double v, int significant = 3);
// "value ± se" with the standard error in the same number format.
std::string fmt_se(double v, double se);

// Box plot (quartiles, whiskers to the 5th/95th percentiles) of |metric| per method for one
// scenario, from trials.csv, over all trials: a failed trial counts as an infinite error, and a
// quantile that reaches the failures is drawn to the top edge (the tic label gives the failure
// rate). Returns false if gnuplot failed.
bool boxplot_by_method(const SectionContext& ctx, const Table& trials, const std::string& scenario,
                       const std::string& metric, const std::string& stem,
                       const std::string& ylabel, bool log_scale);

// The summary table of any study (scenario × method), key columns only.
void render_summary_table(const SectionContext& ctx, const Table& summary,
                          const std::string& caption);

// Every dedicated section, one line each: X(the output's "experiment" in its manifest, the
// renderer's stem (render_<stem> in section_<stem>.cpp), the section's heading). The order of
// these lines is not the report's: sections follow the run's order, the "position" each
// experiment's manifest records (its place in the experiment registry).
#define ARCID_REPORT_SECTIONS(X)                                                                  \
  X("fitter-comparison", fitter_comparison, "2D circle fitters: the dissertation's comparison")   \
  X("noise-arc-sweep", noise_arc_sweep, "2D circle fitters against the KCR bound")                \
  X("identification-simulated", identification, "Ankle-axis identification on the model: Fig. 5") \
  X("identification-experimental", identification,                                                \
    "Ankle-axis identification with the experimental protocol: Fig. 6")                           \
  X("observability", observability, "Observability of the identification and pose-set selection") \
  X("axis-methods", axis_methods, "When is the arc method good enough? Axis methods compared")    \
  X("ankle-workspace", ankle_workspace, "The ankle workspace: Tables 1-3 and Fig. 2")             \
  X("robot-design", robot_design, "The 2-DOF ankle robot: design check (sec. 3.3)")               \
  X("adversarial", adversarial, "Adversarial inputs: every method on the corpus")                 \
  X("mpi-scaling", mpi_scaling, "Scaling of a run over threads and MPI ranks")                    \
  X("benchmarks", benchmarks, "Speed of the fitters (arcid-bench)")

#define ARCID_DECLARE_SECTION(experiment, stem, title) \
  void render_##stem(const SectionContext& ctx);
ARCID_REPORT_SECTIONS(ARCID_DECLARE_SECTION)
#undef ARCID_DECLARE_SECTION

struct Section {
  std::string_view experiment;
  std::string_view title;
  void (*render)(const SectionContext&);
};

// The registered sections, and the one that renders `experiment` (nullptr if none does).
std::span<const Section> sections();
const Section* find_section(std::string_view experiment);

// For an output no section renders: the summary table of a Monte Carlo study (summary.csv), or,
// for any other output, a line saying no section renders it and which files it holds.
void render_generic(const SectionContext& ctx);

}  // namespace arcid::reports
