// libFuzzer target: the CSV point reader on arbitrary bytes. The first byte picks 2D or 3D.
// Properties: it either throws CsvError with a line number inside the input (0: the whole
// input), or returns a matrix with the requested number of rows. Any other exception, a crash
// or a sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "arcid/core/csv.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const int dims = (data[0] % 2) == 0 ? 2 : 3;
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  std::istringstream in(text);
  try {
    const Eigen::MatrixXd points = arcid::read_points_csv(in, dims, "fuzz");
    arcid::fuzz::require(points.rows() == dims);
  } catch (const arcid::CsvError& e) {
    // Lines are 1-based (0: the whole input, e.g. no data rows); a file has at most one line per
    // byte (plus the last, unterminated one).
    arcid::fuzz::require(e.line() >= 0 && e.line() <= static_cast<int>(text.size()) + 1);
  }
  return 0;
}
