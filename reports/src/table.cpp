#include "table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <stdexcept>

namespace arcid::reports {
namespace {

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else if (c != '\r') {
      fields.back() += c;
    }
  }
  return fields;
}

}  // namespace

Table Table::read(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ":0: cannot open file");
  Table t;
  t.path_ = path;
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty()) continue;
    auto fields = split_csv_line(line);
    if (t.header_.empty()) {
      t.header_ = std::move(fields);
      continue;
    }
    if (fields.size() != t.header_.size()) {
      throw std::runtime_error(path.string() + ":" + std::to_string(line_number) + ": " +
                               std::to_string(fields.size()) + " fields, header has " +
                               std::to_string(t.header_.size()));
    }
    t.rows_.push_back(std::move(fields));
  }
  if (t.header_.empty()) throw std::runtime_error(path.string() + ":1: empty table");
  return t;
}

bool Table::has(const std::string& column) const {
  return std::find(header_.begin(), header_.end(), column) != header_.end();
}

std::size_t Table::index(const std::string& column) const {
  const auto it = std::find(header_.begin(), header_.end(), column);
  if (it == header_.end()) {
    throw std::runtime_error(path_.string() + ": no column '" + column + "'");
  }
  return static_cast<std::size_t>(it - header_.begin());
}

const std::string& Table::at(std::size_t row, const std::string& column) const {
  return rows_.at(row)[index(column)];
}

double Table::number(std::size_t row, const std::string& column) const {
  const std::string& f = at(row, column);
  if (f == "nan" || f.empty()) return std::nan("");
  if (f == "inf") return INFINITY;
  if (f == "-inf") return -INFINITY;
  double v = 0.0;
  const auto res = std::from_chars(f.data(), f.data() + f.size(), v);
  return res.ec == std::errc() ? v : std::nan("");
}

std::vector<std::size_t> Table::where(const std::string& column, const std::string& value) const {
  const std::size_t c = index(column);
  std::vector<std::size_t> out;
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    if (rows_[r][c] == value) out.push_back(r);
  }
  return out;
}

std::vector<std::string> Table::distinct(const std::string& column) const {
  const std::size_t c = index(column);
  std::vector<std::string> out;
  for (const auto& row : rows_) {
    if (std::find(out.begin(), out.end(), row[c]) == out.end()) out.push_back(row[c]);
  }
  return out;
}

}  // namespace arcid::reports
