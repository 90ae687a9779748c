// Options by name through the registry (fit_with_options): every entry's with_options starts
// from the options its fit runs with, each listed field takes its own value back unchanged, and
// a field set by name changes the fit as setting it in code does.
#include <gtest/gtest.h>

#include <numbers>
#include <string>
#include <vector>

#include "arcid/fitters/circle2/chernov_lesort.hpp"
#include "arcid/fitters/circle2/karimaki.hpp"
#include "arcid/fitters/circle2/landau.hpp"
#include "arcid/fitters/circle2/lm.hpp"
#include "arcid/fitters/circle2/riemann.hpp"
#include "arcid/fitters/circle2/thomas.hpp"
#include "arcid/fitters/circle2/trust_region.hpp"
#include "arcid/fitters/circle3/constrained.hpp"
#include "arcid/fitters/circle3/geometric3d.hpp"
#include "arcid/fitters/plane/lm.hpp"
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

// Every field of every options struct, set by name to a value other than its default, gives the
// fit that setting it in code gives: a fields() entry wired to the wrong member (or not at all)
// shows. The values are chosen to change each fit on these data (checked: `differs`).
template <typename Method, typename Fit, typename Run>
void expect_by_name_as_in_code(const Method& m, std::vector<NamedOption> given, const Fit& in_code,
                               Run run) {
  const auto c = fit_with_options(m, given);
  ASSERT_FALSE(c.error) << m.name << ": " << c.error->message;
  const std::string what = std::string(m.name) + " " + given.front().name;
  expect_same(run(c.fit), in_code, what);
  const auto plain = run(m.fit);
  const bool differs = plain.summary.iterations != in_code.summary.iterations ||
                       plain.summary.final_cost != in_code.summary.final_cost;
  EXPECT_TRUE(differs) << what << " does not change the fit: the test would not see a mis-wiring";
}

TEST(OptionsByName, EveryFieldReachesItsMember) {
  const Eigen::Matrix2Xd p = arc();
  const auto c2 = [&](std::string_view name) { return *find_circle2_method(name); };
  const auto on2 = [&](const Circle2FitFn& fit) { return fit(p); };
  using S = Circle2Start;
  using Strategy = Circle2TrustRegionOptions::Strategy;
  const auto text = [](const char* s) { return OptionValue(std::string(s)); };
  expect_by_name_as_in_code(c2("lm"), {{"start", text("taubin")}},
                            fit_circle_lm(p, {.start = S::taubin}), on2);
  expect_by_name_as_in_code(c2("lm"), {{"max_iterations", std::int64_t{2}}},
                            fit_circle_lm(p, {.max_iterations = 2}), on2);
  expect_by_name_as_in_code(c2("lm"), {{"gradient_tolerance", 1e-3}},
                            fit_circle_lm(p, {.gradient_tolerance = 1e-3}), on2);
  expect_by_name_as_in_code(c2("lm"), {{"initial_lambda", 10.0}},
                            fit_circle_lm(p, {.initial_lambda = 10.0}), on2);
  expect_by_name_as_in_code(c2("chernov-lesort"), {{"start", text("kasa")}},
                            fit_circle_chernov_lesort(p, {.start = S::kasa}), on2);
  expect_by_name_as_in_code(c2("chernov-lesort"), {{"max_iterations", std::int64_t{2}}},
                            fit_circle_chernov_lesort(p, {.max_iterations = 2}), on2);
  expect_by_name_as_in_code(c2("chernov-lesort"), {{"gradient_tolerance", 1e-3}},
                            fit_circle_chernov_lesort(p, {.gradient_tolerance = 1e-3}), on2);
  expect_by_name_as_in_code(c2("chernov-lesort"), {{"initial_lambda", 10.0}},
                            fit_circle_chernov_lesort(p, {.initial_lambda = 10.0}), on2);
  expect_by_name_as_in_code(c2("trust-region"), {{"start", text("kasa")}},
                            fit_circle_trust_region(p, {.start = S::kasa}), on2);
  expect_by_name_as_in_code(c2("trust-region"), {{"strategy", text("dogleg")}},
                            fit_circle_trust_region(p, {.strategy = Strategy::dogleg}), on2);
  expect_by_name_as_in_code(c2("trust-region"), {{"max_iterations", std::int64_t{1}}},
                            fit_circle_trust_region(p, {.max_iterations = 1}), on2);
  expect_by_name_as_in_code(c2("trust-region"), {{"gradient_tolerance", 1e-3}},
                            fit_circle_trust_region(p, {.gradient_tolerance = 1e-3}), on2);
  expect_by_name_as_in_code(c2("landau"), {{"start", text("kasa")}},
                            fit_circle_landau(p, {.start = S::kasa}), on2);
  expect_by_name_as_in_code(c2("landau"), {{"max_iterations", std::int64_t{5}}},
                            fit_circle_landau(p, {.max_iterations = 5}), on2);
  expect_by_name_as_in_code(c2("landau"), {{"gradient_tolerance", 1e-6}},
                            fit_circle_landau(p, {.gradient_tolerance = 1e-6}), on2);
  expect_by_name_as_in_code(c2("landau"), {{"accelerated", true}},
                            fit_circle_landau(p, {.accelerated = true}), on2);
  expect_by_name_as_in_code(c2("karimaki"), {{"correction", false}},
                            fit_circle_karimaki(p, {.correction = false}), on2);
  expect_by_name_as_in_code(c2("riemann"), {{"weighted", true}},
                            fit_circle_riemann(p, {.weighted = true}), on2);
  expect_by_name_as_in_code(c2("riemann"), {{"mean_square_radius", 4.0}},
                            fit_circle_riemann(p, {.mean_square_radius = 4.0}), on2);
  // Thomas–Chan's raw sums differ from the centred ones by rounding only, far from the origin.
  const Eigen::Matrix2Xd far = (p.array() + 1e4).matrix();
  expect_by_name_as_in_code(c2("thomas"), {{"raw_power_sums", true}},
                            fit_circle_thomas(far, {.raw_power_sums = true}),
                            [&](const Circle2FitFn& fit) { return fit(far); });
  // karimaki's noise_sigma sets only the covariance, which Circle2Fit does not carry: its
  // wiring is checked through the parameters.
  const std::vector<NamedOption> sigma{{"noise_sigma", 0.25}};
  const auto karimaki = fit_with_options(c2("karimaki"), sigma);
  ASSERT_FALSE(karimaki.error);
  EXPECT_EQ(karimaki.fields[1].name, "noise_sigma");
  EXPECT_EQ(karimaki.fields[1].value, OptionValue(0.25));

  const Eigen::Matrix3Xd q = arc3();
  const auto on3 = [&](const PlaneFitFn& fit) { return fit(q); };
  const PlaneMethod& plane_lm = *find_plane_method("lm");
  const PlaneMethod& tsvd = *find_plane_method("tsvd-gn");
  expect_by_name_as_in_code(plane_lm, {{"max_iterations", std::int64_t{1}}},
                            fit_plane_lm(q, {.max_iterations = 1}), on3);
  expect_by_name_as_in_code(plane_lm, {{"column_scaling", false}},
                            fit_plane_lm(q, {.column_scaling = false}), on3);
  expect_by_name_as_in_code(tsvd, {{"max_iterations", std::int64_t{1}}},
                            fit_plane_tsvd_gn(q, {.max_iterations = 1}), on3);
  expect_by_name_as_in_code(tsvd, {{"column_scaling", false}},
                            fit_plane_tsvd_gn(q, {.column_scaling = false}), on3);
  expect_by_name_as_in_code(tsvd, {{"relative_threshold", 0.5}},
                            fit_plane_tsvd_gn(q, {.relative_threshold = 0.5}), on3);
  const PlaneFitFn svd = find_plane_method("svd")->fit;
  const auto on3c = [&](const Circle3FitFn& fit) { return fit(q, svd); };
  expect_by_name_as_in_code(*find_circle3_method("constrained"),
                            {{"max_iterations", std::int64_t{1}}},
                            fit_circle3_constrained(q, {.max_iterations = 1}), on3c);
  expect_by_name_as_in_code(*find_circle3_method("geometric3d"),
                            {{"max_iterations", std::int64_t{1}}},
                            fit_circle3_geometric3d(q, {.max_iterations = 1}), on3c);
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
