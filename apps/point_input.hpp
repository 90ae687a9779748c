// The point-file options of fit2d, fit3d and identify: column selection and the length unit
// (carried into the output, never converted).
#pragma once

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "arcid/core/csv.hpp"
#include "arcid/core/length_unit.hpp"

namespace arcid::cli {

struct PointInputArgs {
  std::vector<std::string> columns;
  std::string units;  // empty: not given ("input")
};

inline void add_point_input_options(CLI::App* cmd, PointInputArgs& a) {
  cmd->add_option("--columns", a.columns,
                  "Coordinate columns, comma-separated: header names or 1-based numbers "
                  "(default: every row is exactly the coordinates)")
      ->delimiter(',');
  cmd->add_option("--units", a.units, "Length unit of the points, reported with the results")
      ->check(CLI::IsMember({"mm", "m", "in"}));
}

inline PointCsvOptions csv_options(const PointInputArgs& a) { return {.columns = a.columns}; }

inline std::optional<LengthUnit> length_unit(const PointInputArgs& a) {
  return a.units.empty() ? std::nullopt : length_unit_from_string(a.units);
}

inline std::string length_unit_name(const PointInputArgs& a) {
  return a.units.empty() ? "input" : a.units;
}

// Standard input is read when --input is "-" or when it is not given and standard input is
// not a terminal (a pipe or a file); otherwise false: the caller prints the usage.
inline bool resolve_input(std::string& input) {
  if (!input.empty()) return true;
  if (::isatty(STDIN_FILENO)) return false;
  input = "-";
  return true;
}

}  // namespace arcid::cli
