// CSV text (as the experiments write it: a header line, no quoting) as rows of column → cell, for
// tests that check output files by column name.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace arcid::test {

using CsvRow = std::map<std::string, std::string>;

std::vector<CsvRow> parse_csv_rows(const std::string& text);

// The whole file as text (bytes as written; empty when it cannot be read).
std::string read_text_file(const std::filesystem::path& path);

// The cell of `column` as a number; a test failure (and NaN) when the column is missing.
double csv_number(const CsvRow& row, const std::string& column);

}  // namespace arcid::test
