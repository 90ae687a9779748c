// Internal: a tidy CSV table as written by the experiments (header + rows of fields).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace arcid::reports {

class Table {
 public:
  // Throws std::runtime_error naming file and line for a missing file or a ragged row.
  static Table read(const std::filesystem::path& path);

  [[nodiscard]] bool has(const std::string& column) const;
  [[nodiscard]] std::size_t index(const std::string& column) const;  // throws if absent
  [[nodiscard]] std::size_t rows() const { return rows_.size(); }
  [[nodiscard]] const std::string& at(std::size_t row, const std::string& column) const;
  [[nodiscard]] double number(std::size_t row, const std::string& column) const;  // NaN if not
  // Rows whose `column` equals `value`, in file order.
  [[nodiscard]] std::vector<std::size_t> where(const std::string& column,
                                               const std::string& value) const;
  // Distinct values of a column in order of first appearance.
  [[nodiscard]] std::vector<std::string> distinct(const std::string& column) const;

 private:
  std::filesystem::path path_;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace arcid::reports
