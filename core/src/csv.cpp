#include "arcid/core/csv.hpp"

#include <fstream>
#include <iostream>
#include <string_view>
#include <vector>

#include "text_fields.hpp"

namespace arcid {
namespace {

using detail::parse_double;
using detail::split_fields;

template <int Dims>
Eigen::Matrix<double, Dims, Eigen::Dynamic> read_file(const std::string& path) {
  Eigen::MatrixXd m;
  if (path == "-") {
    m = read_points_csv(std::cin, Dims, "<stdin>");
  } else {
    std::ifstream in(path);
    if (!in) throw CsvError(path, 0, "cannot open file");
    m = read_points_csv(in, Dims, path);
  }
  return m;
}

}  // namespace

CsvError::CsvError(const std::string& source, int line, const std::string& what)
    : std::runtime_error(source + ":" + std::to_string(line) + ": " + what), line_(line) {}

Eigen::MatrixXd read_points_csv(std::istream& in, int dims, const std::string& source_name) {
  std::vector<double> values;
  std::string raw;
  int line_number = 0;
  bool seen_content = false;
  while (std::getline(in, raw)) {
    ++line_number;
    const std::string_view line = detail::content_of(raw);
    if (line.empty()) continue;
    const auto fields = split_fields(line);
    std::vector<double> row;
    row.reserve(fields.size());
    bool numeric = true;
    for (const auto f : fields) {
      const auto v = parse_double(f);
      if (!v) {
        numeric = false;
        break;
      }
      row.push_back(*v);
    }
    if (!numeric) {
      // Only the first content line may be a header, and only if no field parses as a number.
      bool any_number = false;
      for (const auto f : fields) any_number = any_number || parse_double(f).has_value();
      if (!seen_content && !any_number) {
        seen_content = true;
        continue;
      }
      throw CsvError(
          source_name, line_number,
          "expected " + std::to_string(dims) + " numeric fields, got '" + std::string(line) + "'");
    }
    if (static_cast<int>(row.size()) != dims) {
      throw CsvError(
          source_name, line_number,
          "expected " + std::to_string(dims) + " fields, got " + std::to_string(row.size()));
    }
    seen_content = true;
    values.insert(values.end(), row.begin(), row.end());
  }
  if (in.bad()) throw CsvError(source_name, line_number, "read error");
  const auto n = static_cast<Eigen::Index>(values.size()) / dims;
  return Eigen::Map<const Eigen::MatrixXd>(values.data(), dims, n);
}

Eigen::Matrix2Xd read_points2(const std::string& path) { return read_file<2>(path); }
Eigen::Matrix3Xd read_points3(const std::string& path) { return read_file<3>(path); }

}  // namespace arcid
