// Reading point sets from CSV: one point per row, `x,y` (2D) or `x,y,z` (3D).
//
// Accepted: an optional header line (first non-comment line whose fields are not all numbers),
// `#` comments (whole-line or trailing), blank lines, spaces around fields, Windows line ends.
// Anything else is an error naming the source and the 1-based line number.
#pragma once

#include <Eigen/Core>
#include <iosfwd>
#include <stdexcept>
#include <string>

namespace arcid {

class CsvError : public std::runtime_error {
 public:
  CsvError(const std::string& source, int line, const std::string& what);
  [[nodiscard]] int line() const { return line_; }

 private:
  int line_;
};

// Returns a dims×n matrix (one point per column). Throws CsvError.
Eigen::MatrixXd read_points_csv(std::istream& in, int dims, const std::string& source_name);

// Reads a file, or standard input when `path` is "-". Throws CsvError (also for an unreadable
// file, with line 0).
Eigen::Matrix2Xd read_points2(const std::string& path);
Eigen::Matrix3Xd read_points3(const std::string& path);

}  // namespace arcid
