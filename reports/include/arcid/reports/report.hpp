// The report: reads experiment output folders (one per experiment, as written by `arcid run`
// or `arcid reproduce`) and writes index.html and report.md with every figure (gnuplot → SVG and
// PNG) and table, each beside the dissertation's number where it has one. It never reruns a fit.
#pragma once

#include <filesystem>

namespace arcid::reports {

struct ReportFiles {
  std::filesystem::path html;
  std::filesystem::path markdown;
  int sections = 0;      // experiments found and rendered
  bool figures = false;  // false when gnuplot is not available (the text says so)
};

// `in` holds <experiment>/manifest.json folders; the report goes to `out` (created), its
// report.md and index.html written atomically. Throws std::invalid_argument, before creating
// anything, when `in` is not a folder or holds no experiment output (saying what it expected),
// and std::runtime_error for unreadable or malformed inputs (naming file and line).
ReportFiles write_report(const std::filesystem::path& in, const std::filesystem::path& out);

}  // namespace arcid::reports
