// Internal: one renderer per experiment (reports/src/section_<name>.cpp), listed in report.cpp.
// A renderer reads only the files in its experiment's output folder.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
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

void render_fitter_comparison(const SectionContext& ctx);
void render_noise_arc_sweep(const SectionContext& ctx);
void render_ankle_workspace(const SectionContext& ctx);
void render_robot_design(const SectionContext& ctx);
void render_mpi_scaling(const SectionContext& ctx);
void render_benchmarks(const SectionContext& ctx);
void render_identification(const SectionContext& ctx);
void render_observability(const SectionContext& ctx);
void render_adversarial(const SectionContext& ctx);
void render_axis_methods(const SectionContext& ctx);
void render_generic_study(const SectionContext& ctx);

}  // namespace arcid::reports
