// Options given by name (core/named_options.hpp) on a struct of every field kind: values reach
// the right field with the right type, and every mistake is reported, never ignored.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "arcid/core/named_options.hpp"

namespace arcid {
namespace {

enum class Colour { red, green };
constexpr std::array<EnumName<Colour>, 2> kColourNames{
    {{"red", Colour::red}, {"green", Colour::green}}};

struct Sample {
  bool flag = false;
  int count = 7;
  double scale = 0.5;
  Colour colour = Colour::red;
  template <typename Visit>
  void fields(Visit&& visit) {
    visit("flag", flag);
    visit("count", count);
    visit("scale", scale);
    visit("colour", colour, kColourNames);
  }
};

struct NoFields {
  int hidden = 1;
};

std::optional<NamedOptionsError> set(Sample& s, std::vector<NamedOption> given) {
  return set_named_options(s, std::span<const NamedOption>(given));
}

TEST(NamedOptions, EachKindReachesItsField) {
  Sample s;
  ASSERT_FALSE(set(s, {{"flag", true},
                       {"count", std::int64_t{-3}},
                       {"scale", 2.25},
                       {"colour", std::string("green")}}));
  EXPECT_TRUE(s.flag);
  EXPECT_EQ(s.count, -3);
  EXPECT_EQ(s.scale, 2.25);
  EXPECT_EQ(s.colour, Colour::green);
  // An integer is a number; untouched fields keep their values.
  Sample t;
  ASSERT_FALSE(set(t, {{"scale", std::int64_t{4}}}));
  EXPECT_EQ(t.scale, 4.0);
  EXPECT_EQ(t.count, 7);
  EXPECT_FALSE(t.flag);
}

TEST(NamedOptions, MistakesAreReportedByKind) {
  using K = NamedOptionsError::Kind;
  const auto expect = [](std::vector<NamedOption> given, K kind, const std::string& words) {
    Sample s;
    const auto e = set(s, std::move(given));
    ASSERT_TRUE(e) << words;
    EXPECT_EQ(e->kind, kind) << e->message;
    EXPECT_NE(e->message.find(words), std::string::npos) << e->message;
  };
  expect({{"cout", std::int64_t{1}}}, K::unknown_name,
         "no option 'cout' (its options: flag, count, scale, colour)");
  expect({{"count", std::string("many")}}, K::wrong_type,
         "option 'count' must be an integer in the range of int, got the text 'many'");
  expect({{"count", 1.5}}, K::wrong_type, "got the number 1.5");
  expect({{"count", 2.0}}, K::wrong_type, "got the number 2.0");
  expect({{"count", std::int64_t{1} << 40}}, K::wrong_type, "got the integer 1099511627776");
  expect({{"flag", std::int64_t{1}}}, K::wrong_type, "option 'flag' must be true or false");
  expect({{"scale", true}}, K::wrong_type, "option 'scale' must be a number, got the boolean");
  expect({{"colour", std::string("blue")}}, K::unknown_choice,
         "option 'colour' must be one of red, green, got the text 'blue'");
  expect({{"colour", std::int64_t{0}}}, K::wrong_type, "must be one of red, green");
  expect({{"count", std::int64_t{1}}, {"count", std::int64_t{2}}}, K::unknown_name,
         "option 'count' is given twice");
  NoFields none;
  const std::vector<NamedOption> given{{"hidden", std::int64_t{2}}};
  const auto e = set_named_options(none, std::span<const NamedOption>(given));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->message, "no option 'hidden' (it takes none)");
  EXPECT_EQ(none.hidden, 1);
}

TEST(NamedOptions, FieldsListTheCurrentValues) {
  Sample s;
  s.count = 9;
  const std::vector<OptionField> f = named_option_fields(s);
  ASSERT_EQ(f.size(), 4u);
  EXPECT_EQ(f[0].name, "flag");
  EXPECT_EQ(f[0].type, "bool");
  EXPECT_EQ(f[0].value, OptionValue(false));
  EXPECT_EQ(f[1].type, "int");
  EXPECT_EQ(f[1].value, OptionValue(std::int64_t{9}));
  EXPECT_EQ(f[2].type, "real");
  EXPECT_EQ(f[2].value, OptionValue(0.5));
  EXPECT_EQ(f[3].type, "choice");
  EXPECT_EQ(f[3].value, OptionValue(std::string("red")));
  EXPECT_EQ(f[3].choices, (std::vector<std::string>{"red", "green"}));
  EXPECT_TRUE(named_option_fields(NoFields{}).empty());
}

TEST(NamedOptions, ParsedTextHasTheNarrowestType) {
  EXPECT_EQ(parse_option_value("true"), OptionValue(true));
  EXPECT_EQ(parse_option_value("false"), OptionValue(false));
  EXPECT_EQ(parse_option_value("-12"), OptionValue(std::int64_t{-12}));
  EXPECT_EQ(parse_option_value("1e-13"), OptionValue(1e-13));
  EXPECT_EQ(parse_option_value("0.25"), OptionValue(0.25));
  EXPECT_EQ(parse_option_value("inf"), OptionValue(std::numeric_limits<double>::infinity()));
  EXPECT_EQ(parse_option_value("kasa"), OptionValue(std::string("kasa")));
  EXPECT_EQ(parse_option_value("12abc"), OptionValue(std::string("12abc")));
  EXPECT_EQ(parse_option_value(""), OptionValue(std::string()));
  EXPECT_TRUE(std::isnan(std::get<double>(parse_option_value("nan"))));
}

TEST(NamedOptions, ValueTextReadsBackExactly) {
  for (const double x : {0.1, 1e-12, 1.0 / 3.0, -2.5e300, 4.9e-324}) {
    EXPECT_EQ(parse_option_value(option_value_text(x)), OptionValue(x)) << x;
  }
  EXPECT_EQ(option_value_text(0.01), "0.01");
  EXPECT_EQ(option_value_text(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(option_value_text(std::int64_t{-4}), "-4");
  EXPECT_EQ(option_value_text(true), "true");
}

}  // namespace
}  // namespace arcid
