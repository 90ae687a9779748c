// Validators for the command line's options: every numeric option is finite and inside its
// stated range, every file name non-empty. A violation is a usage error (exit 2) whose message
// names the option and the valid range. (CLI11's own Range lets NaN through and wraps a
// negative value given to an unsigned option.) Each validator's description is the range, so
// `--help` states it.
#pragma once

#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>

namespace arcid::cli {

// A finite number in [lo, hi], or (lo, hi] when `open_low`.
inline CLI::Validator number_in(double lo, double hi, bool open_low = false) {
  std::ostringstream range;
  range << (open_low ? "(" : "[") << lo << ", " << hi << "]";
  const std::string text = range.str();
  return CLI::Validator(
      [=](std::string& value) -> std::string {
        std::size_t used = 0;
        double v = std::nan("");
        try {
          v = std::stod(value, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        const bool inside =
            used == value.size() && std::isfinite(v) && (open_low ? v > lo : v >= lo) && v <= hi;
        return inside ? std::string() : "'" + value + "' is not a finite number in " + text;
      },
      "number in " + text);
}

// A positive finite number.
inline CLI::Validator positive_number() {
  return number_in(0.0, std::numeric_limits<double>::max(), true).description("number > 0");
}

// An integer in [lo, hi] (parsed as written: "-1" is not wrapped to a large unsigned value).
template <typename Int>
CLI::Validator integer_in(Int lo, Int hi) {
  const std::string text = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [=](std::string& value) -> std::string {
        Int v{};
        const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
        const bool inside =
            ec == std::errc() && end == value.data() + value.size() && v >= lo && v <= hi;
        return inside ? std::string() : "'" + value + "' is not an integer in " + text;
      },
      "integer in " + text);
}

inline const CLI::Validator& non_empty() {
  static const CLI::Validator check(
      [](std::string& value) { return value.empty() ? std::string("empty name") : std::string(); },
      "non-empty");
  return check;
}

}  // namespace arcid::cli
