#include "arcid/core/named_options.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <system_error>

namespace arcid {

OptionValue parse_option_value(std::string_view text) {
  if (text == "true") return true;
  if (text == "false") return false;
  const char* first = text.data();
  const char* last = first + text.size();
  std::int64_t integer = 0;
  if (const auto [end, ec] = std::from_chars(first, last, integer);
      ec == std::errc{} && end == last) {
    return integer;
  }
  double real = 0.0;
  if (const auto [end, ec] = std::from_chars(first, last, real); ec == std::errc{} && end == last) {
    return real;
  }
  return std::string(text);
}

std::string option_value_text(const OptionValue& value) {
  if (const auto* b = std::get_if<bool>(&value)) return *b ? "true" : "false";
  if (const auto* i = std::get_if<std::int64_t>(&value)) return std::to_string(*i);
  if (const auto* d = std::get_if<double>(&value)) {
    if (std::isnan(*d)) return "nan";  // to_chars' spelling varies with the sign bit
    std::array<char, 32> buffer{};     // the longest shortest form, -2.2250738585072014e-308, is 24
    char* end = std::to_chars(buffer.data(), buffer.data() + buffer.size(), *d).ptr;
    return std::string(buffer.data(), end);
  }
  return std::get<std::string>(value);
}

namespace detail {

std::string describe_given(const OptionValue& value) {
  if (std::holds_alternative<bool>(value)) return "the boolean " + option_value_text(value);
  if (std::holds_alternative<std::int64_t>(value)) return "the integer " + option_value_text(value);
  if (const auto* d = std::get_if<double>(&value)) {
    // 2.0 given for an integer must not read "got the number 2".
    const bool whole = std::isfinite(*d) && std::trunc(*d) == *d && std::abs(*d) < 1e15;
    return "the number " + option_value_text(value) + (whole ? ".0" : "");
  }
  return "the text '" + option_value_text(value) + "'";
}

NamedOptionsError unknown_option(const NamedOption& given, std::span<const OptionField> fields) {
  std::string names;
  for (const auto& f : fields) names += (names.empty() ? "" : ", ") + f.name;
  return {NamedOptionsError::Kind::unknown_name,
          "no option '" + given.name + "' (" +
              (names.empty() ? std::string("it takes none") : "its options: " + names) + ")"};
}

std::optional<NamedOptionsError> repeated_option(std::span<const NamedOption> given) {
  for (std::size_t i = 0; i < given.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (given[i].name == given[j].name) {
        return NamedOptionsError{NamedOptionsError::Kind::unknown_name,
                                 "option '" + given[i].name + "' is given twice"};
      }
    }
  }
  return std::nullopt;
}

}  // namespace detail
}  // namespace arcid
