// The adversarial corpus against every registered 2D, plane and 3D circle method: each
// case's expected outcome (experiments/adversarial_corpus.hpp) for each method, so no method
// crashes, labels a non-finite result ok, or returns a wrong circle as ok. Speed is not asserted.
#include <gtest/gtest.h>

#include <cstdlib>
#include <set>
#include <string>

#include "arcid/experiments/adversarial_corpus.hpp"

namespace arcid::exp {
namespace {

// Every case but the large one is small; the whole table runs in well under a second, so each
// test below (CTest runs each in its own process) recomputes it with a 10³-point large case.
constexpr int kSmallLargeCase = 1000;

// The large case alone at full size: 10⁶ points in an optimised build (~1 s per method, ~30 s in
// all on a loaded 2-core machine). AddressSanitizer slows every access 3-10× and a Debug build
// (-O0 Eigen) far more, so those run 10⁵ and 10⁴ points; ARCID_ADVERSARIAL_LARGE_POINTS
// overrides any of them.
#if defined(__SANITIZE_ADDRESS__)
constexpr int kLargePoints = 100'000;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr int kLargePoints = 100'000;
#elif defined(NDEBUG)
constexpr int kLargePoints = 1'000'000;
#else
constexpr int kLargePoints = 10'000;
#endif
#elif defined(NDEBUG)
constexpr int kLargePoints = 1'000'000;
#else
constexpr int kLargePoints = 10'000;
#endif

int large_points() {
  if (const char* env = std::getenv("ARCID_ADVERSARIAL_LARGE_POINTS")) {
    const int n = std::atoi(env);
    if (n >= 3) return n;
  }
  return kLargePoints;
}

const std::vector<AdversarialRow>& rows() {
  static const std::vector<AdversarialRow> r =
      run_adversarial(MethodSet{}, {.large_points = kSmallLargeCase, .only = {}});
  return r;
}

void expect_pass(const AdversarialRow& r) {
  EXPECT_TRUE(r.verdict.pass) << r.family << " " << r.method << " on " << r.case_name << " ("
                              << r.points << " points, expected "
                              << to_string(r.expectation.outcome) << "): " << r.verdict.reason
                              << " [" << r.summary.message << "]";
}

TEST(Adversarial, EveryMethodMeetsEveryCasesExpectation) {
  for (const AdversarialRow& r : rows()) expect_pass(r);
}

TEST(Adversarial, TheLargeCaseAtFullSize) {
  const int n = large_points();
  const auto large = run_adversarial(MethodSet{}, {.large_points = n, .only = "large_n"});
  ASSERT_EQ(large.size(),
            circle2_methods().size() + plane_methods().size() + circle3_methods().size());
  for (const AdversarialRow& r : large) {
    EXPECT_EQ(r.points, n);
    expect_pass(r);
  }
}

TEST(Adversarial, NoOutputIsNonFiniteAndOkAlwaysCarriesOne) {
  for (const AdversarialRow& r : rows()) {
    SCOPED_TRACE(r.family + " " + r.method + " on " + r.case_name);
    if (r.summary.output_written) {
      EXPECT_TRUE(r.verdict.finite);
    }
    if (r.summary.status == FitStatus::ok) {
      EXPECT_TRUE(r.summary.output_written);
    }
  }
}

// Every registered method appears on every case of its family, so a new method is covered
// without editing the corpus.
TEST(Adversarial, CoversEveryRegisteredMethodOnEveryCase) {
  const auto count = [](const std::string& family) {
    std::set<std::pair<std::string, std::string>> seen;
    for (const AdversarialRow& r : rows()) {
      if (r.family == family) seen.insert({r.method, r.case_name});
    }
    return seen.size();
  };
  const CorpusOptions small{.large_points = 10, .only = {}};
  EXPECT_EQ(count("circle2"), circle2_methods().size() * circle2_corpus(small).size());
  EXPECT_EQ(count("plane"), plane_methods().size() * circle3_corpus(small).size());
  EXPECT_EQ(count("circle3"), circle3_methods().size() * circle3_corpus(small).size());
  EXPECT_EQ(count("axis"), axis_methods().size() * axis_corpus(small).size());
}

// The expectations are not vacuous: the exactly-stated cases give their status, and the
// geometric fits find the W example's optimum below the points.
TEST(Adversarial, KeyCasesHaveTheirSpecificOutcome) {
  for (const AdversarialRow& r : rows()) {
    SCOPED_TRACE(r.family + " " + r.method + " on " + r.case_name);
    if (r.case_name == "empty" || r.case_name == "two_points") {
      EXPECT_EQ(r.summary.status, FitStatus::too_few_points);
    }
    if (r.case_name.starts_with("nan") || r.case_name.find("inf") != std::string::npos) {
      EXPECT_EQ(r.summary.status, FitStatus::non_finite_input);
    }
    if (r.case_name == "all_equal" || r.case_name == "collinear") {
      EXPECT_EQ(r.summary.status, FitStatus::degenerate_input);
    }
    if (r.family == "axis" &&
        (r.case_name == "axis_exact_hinge" || r.case_name == "axis_missing_markers") &&
        r.method != "two-axis") {
      EXPECT_TRUE(r.verdict.correct);
    }
    if (r.family == "axis" && r.method == "two-axis" && r.case_name == "axis_two_axis_exact") {
      EXPECT_TRUE(r.verdict.correct);
    }
    if (r.case_name == "w_example" &&
        (r.method == "chernov-lesort" || r.method == "projected:chernov-lesort")) {
      EXPECT_TRUE(r.verdict.correct);
    }
  }
}

}  // namespace
}  // namespace arcid::exp
