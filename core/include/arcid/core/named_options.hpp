// Options given by name: how a command line, a file or a language binding sets the fields of a
// method's options struct without knowing its type (arcid fit2d --option max_iterations=50,
// Python's fit_circle(p, "lm", max_iterations=50)).
//
// An options struct opts in by listing its settable fields once, in a member template:
//
//   template <typename Visit> void fields(Visit&& visit) {
//     visit("start", start, kCircle2StartNames);   // an enum, by the names of its values
//     visit("max_iterations", max_iterations);     // bool, int or double
//   }
//
// Fields of other types (a plane fit to start from, a callable) are not listed: they are set in
// code. A struct without fields() takes no options by name. Values are checked for their type
// here and for their range by the struct's validate(), when the fit runs (invalid_options).
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

namespace arcid {

using OptionValue = std::variant<bool, std::int64_t, double, std::string>;

struct NamedOption {
  std::string name;
  OptionValue value;
};

// One value of an enum option and its name.
template <typename E>
struct EnumName {
  std::string_view name;
  E value;
};

// Why named options could not be set. A binding maps the kind to its own errors (Python:
// unknown_name and wrong_type raise TypeError, unknown_choice ValueError).
struct NamedOptionsError {
  enum class Kind {
    unknown_name,    // the struct has no field of that name (or the name is given twice)
    wrong_type,      // e.g. text for an integer, or an integer outside int's range
    unknown_choice,  // an enum option given a name none of its values has
  };
  Kind kind;
  std::string message;  // names the option and what it accepts
};

// A settable field: its name, type ("bool", "int", "real" or "choice"), its value (a fresh
// struct's: the default; a choice's is its name) and, for a choice, the allowed names.
struct OptionField {
  std::string name;
  std::string type;
  OptionValue value;
  std::vector<std::string> choices;
};

// "true"/"false" → bool, an integer → int64, a number (1e-9, inf) → double, else the text:
// how a command line's NAME=VALUE gives its value.
OptionValue parse_option_value(std::string_view text);

// The value as text (the shortest form that reads back to the same double).
std::string option_value_text(const OptionValue& value);

namespace detail {

std::string describe_given(const OptionValue& value);  // "the text 'many'", "the integer 3", ...

template <typename T>
inline constexpr bool kPlainOption =
    std::is_same_v<T, bool> || std::is_same_v<T, int> || std::is_same_v<T, double>;

// Lists the fields of an options struct.
class FieldLister {
 public:
  template <typename T>
  void operator()(std::string_view name, const T& field) {
    static_assert(kPlainOption<T>, "a named option is bool, int, double or an enum with names");
    if constexpr (std::is_same_v<T, bool>) {
      fields_.push_back({std::string(name), "bool", field, {}});
    } else if constexpr (std::is_same_v<T, int>) {
      fields_.push_back({std::string(name), "int", static_cast<std::int64_t>(field), {}});
    } else {
      fields_.push_back({std::string(name), "real", field, {}});
    }
  }
  template <typename E, std::size_t N>
  void operator()(std::string_view name, const E& field, const std::array<EnumName<E>, N>& names) {
    OptionField f{std::string(name), "choice", std::string(), {}};
    for (const auto& n : names) {
      f.choices.emplace_back(n.name);
      if (n.value == field) f.value = std::string(n.name);
    }
    fields_.push_back(std::move(f));
  }
  std::vector<OptionField> take() { return std::move(fields_); }

 private:
  std::vector<OptionField> fields_;
};

// Sets the field called `given.name`, if the struct has one; remembers why it could not.
class FieldSetter {
 public:
  explicit FieldSetter(const NamedOption& given) : given_(given) {}

  template <typename T>
  void operator()(std::string_view name, T& field) {
    static_assert(kPlainOption<T>, "a named option is bool, int, double or an enum with names");
    if (name != given_.name) return;
    found_ = true;
    const auto* b = std::get_if<bool>(&given_.value);
    const auto* i = std::get_if<std::int64_t>(&given_.value);
    const auto* d = std::get_if<double>(&given_.value);
    if constexpr (std::is_same_v<T, bool>) {
      if (b != nullptr) return void(field = *b);
      fail(NamedOptionsError::Kind::wrong_type, "true or false");
    } else if constexpr (std::is_same_v<T, int>) {
      if (i != nullptr && *i >= std::numeric_limits<int>::min() &&
          *i <= std::numeric_limits<int>::max()) {
        return void(field = static_cast<int>(*i));
      }
      fail(NamedOptionsError::Kind::wrong_type, "an integer in the range of int");
    } else {
      if (d != nullptr) return void(field = *d);
      if (i != nullptr) return void(field = static_cast<double>(*i));
      fail(NamedOptionsError::Kind::wrong_type, "a number");
    }
  }
  template <typename E, std::size_t N>
  void operator()(std::string_view name, E& field, const std::array<EnumName<E>, N>& names) {
    if (name != given_.name) return;
    found_ = true;
    std::string allowed;
    for (const auto& n : names) allowed += (allowed.empty() ? "" : ", ") + std::string(n.name);
    const auto* text = std::get_if<std::string>(&given_.value);
    if (text == nullptr) return fail(NamedOptionsError::Kind::wrong_type, "one of " + allowed);
    for (const auto& n : names) {
      if (n.name == *text) return void(field = n.value);
    }
    fail(NamedOptionsError::Kind::unknown_choice, "one of " + allowed);
  }

  [[nodiscard]] bool found() const { return found_; }
  std::optional<NamedOptionsError> take_error() { return std::move(error_); }

 private:
  void fail(NamedOptionsError::Kind kind, const std::string& accepted) {
    error_ = NamedOptionsError{kind, "option '" + given_.name + "' must be " + accepted + ", got " +
                                         describe_given(given_.value)};
  }
  const NamedOption& given_;
  bool found_ = false;
  std::optional<NamedOptionsError> error_;
};

NamedOptionsError unknown_option(const NamedOption& given, std::span<const OptionField> fields);
std::optional<NamedOptionsError> repeated_option(std::span<const NamedOption> given);

}  // namespace detail

// The settable fields of `options` with their current values, in the order fields() lists them.
template <typename Options>
std::vector<OptionField> named_option_fields(Options options) {
  detail::FieldLister lister;
  if constexpr (requires { options.fields(lister); }) options.fields(lister);
  return lister.take();
}

// Sets the fields of `options` named in `given`, in order. On the first option that cannot be
// set (unknown or repeated name, wrong type, unknown choice) returns why; `options` may then be
// partly set.
template <typename Options>
std::optional<NamedOptionsError> set_named_options(Options& options,
                                                   std::span<const NamedOption> given) {
  if (auto repeated = detail::repeated_option(given)) return repeated;
  for (const NamedOption& g : given) {
    detail::FieldSetter setter(g);
    if constexpr (requires { options.fields(setter); }) options.fields(setter);
    if (!setter.found()) return detail::unknown_option(g, named_option_fields(options));
    if (auto error = setter.take_error()) return error;
  }
  return std::nullopt;
}

}  // namespace arcid
