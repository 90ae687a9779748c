#include "arcid/core/csv.hpp"

#include <algorithm>
#include <fstream>
#include <iostream>
#include <string_view>
#include <vector>

#include "arcid/core/file_io.hpp"
#include "text_fields.hpp"

namespace arcid {
namespace {

using detail::parse_double;
using detail::trim;

// ' ' stands for runs of spaces and tabs.
char detect_delimiter(std::string_view line) {
  for (const char c : {',', ';', '\t'}) {
    if (line.find(c) != std::string_view::npos) return c;
  }
  return ' ';
}

std::vector<std::string_view> split_row(std::string_view line, char delimiter) {
  if (delimiter != ' ') return detail::split_fields(line, delimiter);
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while ((start = line.find_first_not_of(" \t", start)) != std::string_view::npos) {
    const auto end = line.find_first_of(" \t", start);
    fields.push_back(line.substr(start, end == std::string_view::npos ? end : end - start));
    start = end;
  }
  return fields;
}

// 0-based field index of each requested column; names need the header.
std::vector<std::size_t> resolve_columns(const PointCsvOptions& options,
                                         const std::vector<std::string>& header,
                                         const std::string& source, int line) {
  std::vector<std::size_t> index;
  for (const std::string& c : options.columns) {
    const bool number = !c.empty() && std::all_of(c.begin(), c.end(),
                                                  [](char ch) { return ch >= '0' && ch <= '9'; });
    if (number) {
      const std::size_t n = std::stoul(c);
      if (n == 0) throw CsvError(source, line, "column numbers start at 1, got 0");
      index.push_back(n - 1);
      continue;
    }
    const auto it = std::find(header.begin(), header.end(), c);
    if (it == header.end()) {
      std::string names;
      for (const std::string& h : header) names += (names.empty() ? "" : ", ") + h;
      throw CsvError(source, line,
                     header.empty() ? "column '" + c + "' is named but the input has no header"
                                    : "no column '" + c + "' in the header (" + names + ")");
    }
    index.push_back(static_cast<std::size_t>(it - header.begin()));
  }
  return index;
}

template <int Dims>
Eigen::Matrix<double, Dims, Eigen::Dynamic> read_file(const std::string& path,
                                                      const PointCsvOptions& options) {
  Eigen::MatrixXd m;
  if (path == "-") {
    m = read_points_csv(std::cin, Dims, "<stdin>", options);
  } else {
    if (const std::string why = open_failure_reason(path); !why.empty()) {
      throw CsvError(path, 0, "cannot open (" + why + ")");
    }
    std::ifstream in(path);
    m = read_points_csv(in, Dims, path, options);
  }
  return m;
}

}  // namespace

namespace {

// "source:line: what", or "source: what" for line 0 (built by appending: GCC 12 warns falsely
// on `":" + std::to_string(line)`).
std::string located(const std::string& source, int line, const std::string& what) {
  std::string text = source;
  if (line > 0) text.append(":").append(std::to_string(line));
  return text.append(": ").append(what);
}

}  // namespace

CsvError::CsvError(const std::string& source, int line, const std::string& what)
    : std::runtime_error(located(source, line, what)), line_(line) {}

Eigen::MatrixXd read_points_csv(std::istream& in, int dims, const std::string& source_name,
                                const PointCsvOptions& options) {
  const bool selected = !options.columns.empty();
  if (selected && static_cast<int>(options.columns.size()) != dims) {
    throw CsvError(source_name, 0,
                   std::to_string(options.columns.size()) + " columns chosen for " +
                       std::to_string(dims) + "D points");
  }
  std::vector<double> values;
  std::vector<std::string> header;
  std::vector<std::size_t> columns;
  std::string raw;
  int line_number = 0;
  bool seen_content = false;
  char delimiter = 0;
  while (std::getline(in, raw)) {
    ++line_number;
    const std::string_view line = detail::content_of(raw);
    if (line.empty()) continue;
    if (delimiter == 0) delimiter = detect_delimiter(line);
    const auto fields = split_row(line, delimiter);
    bool any_number = false;
    for (const auto f : fields) any_number = any_number || parse_double(f).has_value();
    // Only the first content line may be a header, and only if no field parses as a number.
    if (!seen_content && !any_number) {
      seen_content = true;
      for (const auto f : fields) header.emplace_back(trim(f));
      continue;
    }
    if (selected && columns.empty()) {
      columns = resolve_columns(options, header, source_name, line_number);
    }
    seen_content = true;
    if (selected) {
      for (std::size_t k = 0; k < columns.size(); ++k) {
        if (columns[k] >= fields.size()) {
          throw CsvError(source_name, line_number,
                         "no field " + std::to_string(columns[k] + 1) + " (the row has " +
                             std::to_string(fields.size()) + ")");
        }
        const auto v = parse_double(fields[columns[k]]);
        if (!v) {
          throw CsvError(source_name, line_number,
                         "field " + std::to_string(columns[k] + 1) + " is not a number: '" +
                             std::string(trim(fields[columns[k]])) + "'");
        }
        values.push_back(*v);
      }
      continue;
    }
    std::vector<double> row;
    row.reserve(fields.size());
    for (const auto f : fields) {
      const auto v = parse_double(f);
      if (!v) {
        throw CsvError(source_name, line_number,
                       "expected " + std::to_string(dims) + " numeric fields, got '" +
                           std::string(line) + "'");
      }
      row.push_back(*v);
    }
    if (static_cast<int>(row.size()) != dims) {
      throw CsvError(source_name, line_number,
                     "expected " + std::to_string(dims) + " fields, got " +
                         std::to_string(row.size()) +
                         " (choose the coordinate columns by name or number)");
    }
    values.insert(values.end(), row.begin(), row.end());
  }
  if (in.bad()) throw CsvError(source_name, line_number, "read error");
  if (values.empty()) {
    throw CsvError(source_name, 0,
                   header.empty() ? "no data rows" : "no data rows (a header only)");
  }
  const auto n = static_cast<Eigen::Index>(values.size()) / dims;
  return Eigen::Map<const Eigen::MatrixXd>(values.data(), dims, n);
}

Eigen::Matrix2Xd read_points2(const std::string& path, const PointCsvOptions& options) {
  return read_file<2>(path, options);
}
Eigen::Matrix3Xd read_points3(const std::string& path, const PointCsvOptions& options) {
  return read_file<3>(path, options);
}

}  // namespace arcid
