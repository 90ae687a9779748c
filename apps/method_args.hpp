// Registry lookups for method names given on the command line: the entry, or
// std::invalid_argument (exit 2 from main) naming the unknown method. And a method's options
// by name, --option NAME=VALUE (docs/conventions.md §5.3).
#pragma once

#include <CLI/CLI.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "arcid/core/named_options.hpp"
#include "arcid/fitters/registry.hpp"

namespace arcid::cli {

inline constexpr const char* kSeeList = "(see `arcid list`)";

// `hint` follows the message: where the name came from or where the valid names are listed.
inline const Circle2Method& circle2_method_arg(const std::string& name,
                                               const std::string& hint = kSeeList) {
  const Circle2Method* m = find_circle2_method(name);
  if (m == nullptr) throw std::invalid_argument("unknown 2D method '" + name + "' " + hint);
  return *m;
}

inline const PlaneMethod& plane_method_arg(const std::string& name) {
  const PlaneMethod* m = find_plane_method(name);
  if (m == nullptr) throw std::invalid_argument("unknown plane method '" + name + "' " + kSeeList);
  return *m;
}

inline const Circle3Method& circle3_method_arg(const std::string& name) {
  const Circle3Method* m = find_circle3_method(name);
  if (m == nullptr) {
    throw std::invalid_argument("unknown 3D circle method '" + name + "' " + kSeeList);
  }
  return *m;
}

// A repeatable `flag NAME=VALUE` for the options of the method `whose`.
inline void add_named_options(CLI::App* cmd, const std::string& flag,
                              std::vector<std::string>& texts, const std::string& whose) {
  cmd->add_option(flag, texts,
                  "An option of the " + whose +
                      " by name, NAME=VALUE; repeatable (`arcid list --json` lists them)")
      ->type_name("NAME=VALUE")
      ->allow_extra_args(false);
}

// The method's fit with the options `texts` (NAME=VALUE each) set on top of its own; a text
// that is not NAME=VALUE, or an option the method cannot take, is std::invalid_argument.
template <typename Method>
auto fit_with_option_args(const Method& method, const std::vector<std::string>& texts,
                          const std::string& flag) {
  std::vector<NamedOption> given;
  for (const std::string& text : texts) {
    const std::size_t eq = text.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw std::invalid_argument(flag + " '" + text + "' is not NAME=VALUE");
    }
    given.push_back({text.substr(0, eq), parse_option_value(text.substr(eq + 1))});
  }
  auto configured = fit_with_options(method, given);
  if (configured.error) {
    throw std::invalid_argument(configured.error->message + " (see `arcid list --json`)");
  }
  return configured;
}

// An option's value in JSON. JSON has no NaN or infinity: those are the text "nan", "inf" or
// "-inf", which --option reads back as the same value.
inline nlohmann::ordered_json option_json(const OptionValue& value) {
  if (const auto* d = std::get_if<double>(&value); d != nullptr && !std::isfinite(*d)) {
    return option_value_text(value);
  }
  return std::visit([](const auto& v) { return nlohmann::ordered_json(v); }, value);
}

// {name: value} of the options a fit ran with, for --json output.
inline nlohmann::ordered_json options_json(const std::vector<OptionField>& fields) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const OptionField& f : fields) out[f.name] = option_json(f.value);
  return out;
}

// [{name, type, default, choices}] of the options a method takes, for `arcid list --json`.
inline nlohmann::ordered_json option_fields_json(const std::vector<OptionField>& fields) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const OptionField& f : fields) {
    nlohmann::ordered_json field = {
        {"name", f.name}, {"type", f.type}, {"default", option_json(f.value)}};
    if (!f.choices.empty()) field["choices"] = f.choices;
    out.push_back(field);
  }
  return out;
}

}  // namespace arcid::cli
