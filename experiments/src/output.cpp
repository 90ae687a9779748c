#include "arcid/experiments/output.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace arcid::exp {

std::string format_double(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

CsvTable::CsvTable(std::vector<std::string> header) : columns_(header.size()) {
  for (const auto& h : header) field(h);
  end_row();
}

void CsvTable::field(std::string_view f) {
  if (in_row_++ > 0) text_ += ',';
  if (f.find_first_of(",\"\n") == std::string_view::npos) {
    text_ += f;
    return;
  }
  text_ += '"';
  for (const char c : f) {
    if (c == '"') text_ += '"';
    text_ += c;
  }
  text_ += '"';
}

CsvTable& CsvTable::add(std::string_view f) {
  field(f);
  return *this;
}
CsvTable& CsvTable::add(double v) {
  field(format_double(v));
  return *this;
}
CsvTable& CsvTable::add(long long v) {
  field(std::to_string(v));
  return *this;
}

void CsvTable::end_row() {
  if (in_row_ != columns_) {
    throw std::logic_error("CSV row has " + std::to_string(in_row_) + " fields, header has " +
                           std::to_string(columns_));
  }
  text_ += '\n';
  in_row_ = 0;
}

}  // namespace arcid::exp
