// Reading point sets from CSV: one point per row, `x,y` (2D) or `x,y,z` (3D), or any table
// (a motion-capture or digitizer export) whose coordinate columns are chosen by name or number.
//
// Accepted: an optional header line (first non-comment line whose fields are not all numbers),
// `#` comments (whole-line or trailing), blank lines, spaces around fields, Windows line ends.
// The delimiter is that of the first content line: a comma if it has one, else a semicolon,
// else a tab, else runs of spaces. Anything else is an error naming the source and the 1-based
// line number; an input with no data rows (empty, or a header only) is an error too.
// Values are returned as read: the length unit is the caller's to carry (length_unit.hpp).
#pragma once

#include <Eigen/Core>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

namespace arcid {

class CsvError : public std::runtime_error {
 public:
  // line 0: the error concerns the whole source (cannot open it, no data rows).
  CsvError(const std::string& source, int line, const std::string& what);
  [[nodiscard]] int line() const { return line_; }

 private:
  int line_;
};

struct PointCsvOptions {
  // The coordinate fields, in order x, y[, z]: header names ("marker_x") or 1-based field
  // numbers ("2"); other fields are ignored. Empty: every row holds exactly the coordinates.
  std::vector<std::string> columns;
};

// Returns a dims×n matrix (one point per column), n ≥ 1. Throws CsvError.
Eigen::MatrixXd read_points_csv(std::istream& in, int dims, const std::string& source_name,
                                const PointCsvOptions& options = {});

// Reads a file, or standard input when `path` is "-". Throws CsvError (for an unreadable file
// with line 0 and the reason: no such file, a directory, permission denied).
Eigen::Matrix2Xd read_points2(const std::string& path, const PointCsvOptions& options = {});
Eigen::Matrix3Xd read_points3(const std::string& path, const PointCsvOptions& options = {});

}  // namespace arcid
