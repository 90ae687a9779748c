// libFuzzer target: options by name (docs/conventions.md §5.3) on arbitrary bytes. The first
// byte picks a method of the registries (2D, plane, 3D circle, axis); the rest is lines
// NAME=VALUE, parsed as the command line parses them. Properties: fit_with_options either
// returns a fit and no error, or an error whose message names the method and no fit; the fields
// it lists are the method's whatever was given; parsing never throws. The fit itself is not
// run (a valid max_iterations of 2e9 would make an input slow, not wrong).
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "arcid/core/named_options.hpp"
#include "arcid/fitters/axis_method.hpp"
#include "arcid/fitters/registry.hpp"
#include "fuzz_input.hpp"

namespace {

std::vector<arcid::NamedOption> parse_lines(const std::string& text) {
  std::vector<arcid::NamedOption> given;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const std::size_t eq = line.find('=');
    if (eq == std::string::npos) continue;
    given.push_back({line.substr(0, eq), arcid::parse_option_value(line.substr(eq + 1))});
  }
  return given;
}

template <typename Method>
void check(const Method& method, const std::vector<arcid::NamedOption>& given) {
  const auto configured = arcid::fit_with_options(method, given);
  const auto defaults = arcid::fit_with_options(method, {});
  arcid::fuzz::require(!defaults.error && static_cast<bool>(defaults.fit));
  if (configured.error) {
    arcid::fuzz::require(!configured.fit);
    arcid::fuzz::require(configured.error->message.starts_with("method '" +
                                                               std::string(method.name) + "': "));
    return;
  }
  arcid::fuzz::require(static_cast<bool>(configured.fit));
  arcid::fuzz::require(configured.fields.size() == defaults.fields.size());
  for (std::size_t i = 0; i < configured.fields.size(); ++i) {
    arcid::fuzz::require(configured.fields[i].name == defaults.fields[i].name);
    arcid::fuzz::require(configured.fields[i].value.index() == defaults.fields[i].value.index());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::vector<arcid::NamedOption> given =
      parse_lines(std::string(reinterpret_cast<const char*>(data + 1), size - 1));
  const auto circle2 = arcid::circle2_methods();
  const auto plane = arcid::plane_methods();
  const auto circle3 = arcid::circle3_methods();
  const auto axis = arcid::axis_methods();
  std::size_t pick = data[0] % (circle2.size() + plane.size() + circle3.size() + axis.size());
  if (pick < circle2.size()) {
    check(circle2[pick], given);
  } else if ((pick -= circle2.size()) < plane.size()) {
    check(plane[pick], given);
  } else if ((pick -= plane.size()) < circle3.size()) {
    check(circle3[pick], given);
  } else {
    check(axis[pick - circle3.size()], given);
  }
  return 0;
}
