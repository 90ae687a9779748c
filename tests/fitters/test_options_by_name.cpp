// Options by name through the registry (fit_with_options): every entry's with_options starts
// from the options its fit runs with, each listed field takes its own value back unchanged, and
// a field set by name changes the fit as setting it in code does.
#include <gtest/gtest.h>

#include <numbers>
#include <string>
#include <vector>

#include "arcid/fitters/circle2/landau.hpp"
#include "arcid/fitters/circle2/lm.hpp"
#include "arcid/fitters/circle3/geometric3d.hpp"
#include "arcid/fitters/plane/tsvd_gn.hpp"
#include "arcid/fitters/registry.hpp"
#include "arcs.hpp"
#include "arcs3.hpp"

namespace arcid {
namespace {

constexpr double pi = std::numbers::pi;

Eigen::Matrix2Xd arc() {
  return test::add_noise(test::arc_points(Circle2{{1, 2}, 1.0}, 0.3, pi / 3, 20), 0.01,
                         test::seed_for("options-by-name-arc"));
}

Eigen::Matrix3Xd arc3() {
  const Circle3 c{{1, 2, 3}, Eigen::Vector3d(1, 1, 1).normalized(), 2.0};
  return test::add_noise(test::arc3_points(c, 0.2, pi / 2, 30), 0.01,
                         test::seed_for("options-by-name-arc3"));
}

// Bit for bit: the same options run the same arithmetic.
void expect_same(const Circle2Fit& a, const Circle2Fit& b, const std::string& what) {
  EXPECT_EQ(a.summary.status, b.summary.status) << what;
  EXPECT_EQ(a.summary.iterations, b.summary.iterations) << what;
  EXPECT_EQ(a.circle.center.x(), b.circle.center.x()) << what;
  EXPECT_EQ(a.circle.center.y(), b.circle.center.y()) << what;
  EXPECT_EQ(a.circle.radius, b.circle.radius) << what;
}
void expect_same(const PlaneFit& a, const PlaneFit& b, const std::string& what) {
  EXPECT_EQ(a.summary.status, b.summary.status) << what;
  EXPECT_EQ(a.summary.iterations, b.summary.iterations) << what;
  EXPECT_EQ(a.plane.normal, b.plane.normal) << what;
  EXPECT_EQ(a.plane.offset, b.plane.offset) << what;
}
void expect_same(const Circle3Fit& a, const Circle3Fit& b, const std::string& what) {
  EXPECT_EQ(a.summary.status, b.summary.status) << what;
  EXPECT_EQ(a.summary.iterations, b.summary.iterations) << what;
  EXPECT_EQ(a.circle.center, b.circle.center) << what;
  EXPECT_EQ(a.circle.normal, b.circle.normal) << what;
  EXPECT_EQ(a.circle.radius, b.circle.radius) << what;
}

// Every listed field given its listed value, one at a time and all at once.
template <typename Method, typename Run>
void expect_fields_round_trip(const Method& m, Run run) {
  const auto listed = fit_with_options(m, {});
  ASSERT_FALSE(listed.error) << m.name;
  const auto reference = run(m.fit);
  expect_same(run(listed.fit), reference, std::string(m.name) + " with no options");
  std::vector<NamedOption> all;
  for (const OptionField& f : listed.fields) {
    const std::vector<NamedOption> one{{f.name, f.value}};
    const auto c = fit_with_options(m, one);
    ASSERT_FALSE(c.error) << m.name << " " << f.name << ": " << c.error->message;
    expect_same(run(c.fit), reference, std::string(m.name) + " " + f.name);
    all.push_back(one.front());
  }
  const auto c = fit_with_options(m, all);
  ASSERT_FALSE(c.error) << m.name;
  EXPECT_EQ(c.fields.size(), listed.fields.size());
  expect_same(run(c.fit), reference, std::string(m.name) + " all fields");
}

TEST(OptionsByName, EveryCircle2EntryListsTheOptionsItRunsWith) {
  const Eigen::Matrix2Xd p = arc();
  for (const Circle2Method& m : circle2_methods()) {
    expect_fields_round_trip(m, [&](const Circle2FitFn& fit) { return fit(p); });
  }
}

TEST(OptionsByName, EveryPlaneAndCircle3EntryListsTheOptionsItRunsWith) {
  const Eigen::Matrix3Xd p = arc3();
  for (const PlaneMethod& m : plane_methods()) {
    expect_fields_round_trip(m, [&](const PlaneFitFn& fit) { return fit(p); });
  }
  const PlaneFitFn svd = find_plane_method("svd")->fit;
  for (const Circle3Method& m : circle3_methods()) {
    expect_fields_round_trip(m, [&](const Circle3FitFn& fit) { return fit(p, svd); });
  }
}

std::string field_value(const ConfiguredFit<Circle2FitFn>& c, const std::string& name) {
  for (const OptionField& f : c.fields) {
    if (f.name == name) return option_value_text(f.value);
  }
  return "(absent)";
}

TEST(OptionsByName, VariantsStartFromTheirOwnOptions) {
  const auto accelerated = fit_with_options(*find_circle2_method("landau:accelerated"), {});
  EXPECT_EQ(field_value(accelerated, "accelerated"), "true");
  EXPECT_EQ(field_value(fit_with_options(*find_circle2_method("landau"), {}), "accelerated"),
            "false");
  EXPECT_EQ(field_value(fit_with_options(*find_circle2_method("lm:kasa-start"), {}), "start"),
            "kasa");
  EXPECT_EQ(field_value(fit_with_options(*find_circle2_method("lm"), {}), "start"), "hyper");
  EXPECT_EQ(
      field_value(fit_with_options(*find_circle2_method("trust-region:dogleg"), {}), "strategy"),
      "dogleg");
  // A variant's option can be set back: lm:kasa-start with start=hyper is lm.
  const Eigen::Matrix2Xd p = arc();
  const std::vector<NamedOption> hyper{{"start", std::string("hyper")}};
  const auto c = fit_with_options(*find_circle2_method("lm:kasa-start"), hyper);
  ASSERT_FALSE(c.error);
  expect_same(c.fit(p), find_circle2_method("lm")->fit(p), "lm:kasa-start start=hyper");
}

TEST(OptionsByName, ASetFieldActsAsInCode) {
  const Eigen::Matrix2Xd p = arc();
  const std::vector<NamedOption> lm_given{{"max_iterations", std::int64_t{2}},
                                          {"initial_lambda", 1.0}};
  const auto lm = fit_with_options(*find_circle2_method("lm"), lm_given);
  ASSERT_FALSE(lm.error);
  const Circle2Fit by_name = lm.fit(p);
  EXPECT_EQ(by_name.summary.status, FitStatus::max_iterations);
  expect_same(by_name, fit_circle_lm(p, {.max_iterations = 2, .initial_lambda = 1.0}), "lm");

  const std::vector<NamedOption> landau_given{{"accelerated", true}};
  const auto landau = fit_with_options(*find_circle2_method("landau"), landau_given);
  ASSERT_FALSE(landau.error);
  expect_same(landau.fit(p), fit_circle_landau(p, {.accelerated = true}), "landau");

  // Out of range is the fit's to judge: it runs and says invalid_options.
  const std::vector<NamedOption> zero{{"max_iterations", std::int64_t{0}}};
  const auto capped = fit_with_options(*find_circle2_method("lm"), zero);
  ASSERT_FALSE(capped.error);
  EXPECT_EQ(capped.fit(p).summary.status, FitStatus::invalid_options);

  const Eigen::Matrix3Xd q = arc3();
  const std::vector<NamedOption> tsvd_given{{"relative_threshold", 1e-6},
                                            {"column_scaling", false}};
  const auto tsvd = fit_with_options(*find_plane_method("tsvd-gn"), tsvd_given);
  ASSERT_FALSE(tsvd.error);
  expect_same(tsvd.fit(q),
              fit_plane_tsvd_gn(q, {.column_scaling = false, .relative_threshold = 1e-6}),
              "tsvd-gn");

  const PlaneFitFn svd = find_plane_method("svd")->fit;
  const std::vector<NamedOption> one{{"max_iterations", std::int64_t{1}}};
  const auto g3 = fit_with_options(*find_circle3_method("geometric3d"), one);
  ASSERT_FALSE(g3.error);
  expect_same(g3.fit(q, svd), fit_circle3_geometric3d(q, {.max_iterations = 1}), "geometric3d");
  EXPECT_EQ(g3.fit(q, svd).summary.status, FitStatus::max_iterations);
  // projected:<m> takes m's options.
  const auto projected = fit_with_options(*find_circle3_method("projected:lm"), one);
  ASSERT_FALSE(projected.error);
  EXPECT_EQ(projected.fit(q, svd).summary.status, FitStatus::max_iterations);
  EXPECT_EQ(projected.fit(q, svd).summary.iterations, 1);
}

TEST(OptionsByName, ErrorsNameTheMethod) {
  const std::vector<NamedOption> typo{{"max_iter", std::int64_t{3}}};
  const auto lm = fit_with_options(*find_circle2_method("lm"), typo);
  ASSERT_TRUE(lm.error);
  EXPECT_FALSE(lm.fit);
  EXPECT_EQ(lm.error->kind, NamedOptionsError::Kind::unknown_name);
  EXPECT_EQ(lm.error->message,
            "method 'lm': no option 'max_iter' (its options: start, max_iterations, "
            "gradient_tolerance, initial_lambda)");
  const auto hyper = fit_with_options(*find_circle2_method("hyper"), typo);
  ASSERT_TRUE(hyper.error);
  EXPECT_EQ(hyper.error->message, "method 'hyper': no option 'max_iter' (it takes none)");
  const std::vector<NamedOption> bad_start{{"start", std::string("nowhere")}};
  const auto projected = fit_with_options(*find_circle3_method("projected:lm"), bad_start);
  ASSERT_TRUE(projected.error);
  EXPECT_EQ(projected.error->kind, NamedOptionsError::Kind::unknown_choice);
  EXPECT_EQ(projected.error->message,
            "method 'projected:lm': option 'start' must be one of hyper, taubin, kasa, pratt, "
            "got the text 'nowhere'");
  // A project's descriptor without with_options takes none by name, but runs without any.
  Circle2Method own{"own", MethodFamily::algebraic, 3, "test", find_circle2_method("kasa")->fit};
  EXPECT_FALSE(fit_with_options(own, {}).error);
  EXPECT_TRUE(fit_with_options(own, typo).error);
}

}  // namespace
}  // namespace arcid
