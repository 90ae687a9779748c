// Experiment outputs (docs/experiments.md §1.2): tidy CSV and a JSON manifest per run, each written
// to a temporary name and renamed, so a killed run never leaves a half-written file that looks
// complete. Numbers are printed in the shortest form that reads back to the same double, so
// equal results give byte-identical files.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace arcid::exp {

// Writes `contents` to `path` atomically (temporary file in the same directory + rename).
// Throws std::runtime_error on I/O failure.
void write_file_atomic(const std::filesystem::path& path, std::string_view contents);

// Shortest round-trip decimal form; "nan", "inf", "-inf" for non-finite values.
std::string format_double(double v);

// A CSV table built in memory. Fields containing a comma, quote or newline are quoted.
class CsvTable {
 public:
  explicit CsvTable(std::vector<std::string> header);
  CsvTable& add(std::string_view field);
  CsvTable& add(double v);
  CsvTable& add(long long v);
  CsvTable& add(int v) { return add(static_cast<long long>(v)); }
  void end_row();  // throws std::logic_error if the row's field count does not match the header
  [[nodiscard]] const std::string& text() const { return text_; }
  [[nodiscard]] std::size_t columns() const { return columns_; }

 private:
  void field(std::string_view f);
  std::string text_;
  std::size_t columns_;
  std::size_t in_row_ = 0;
};

}  // namespace arcid::exp
