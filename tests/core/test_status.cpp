#include <gtest/gtest.h>

#include "arcid/core/status.hpp"

namespace arcid {
namespace {

TEST(FitStatus, RoundTripsThroughStrings) {
  for (const auto s :
       {FitStatus::ok, FitStatus::max_iterations, FitStatus::too_few_points,
        FitStatus::non_finite_input, FitStatus::degenerate_input, FitStatus::numerical_failure,
        FitStatus::invalid_options, FitStatus::not_run}) {
    const auto back = fit_status_from_string(to_string(s));
    ASSERT_TRUE(back.has_value()) << to_string(s);
    EXPECT_EQ(*back, s);
  }
  EXPECT_FALSE(fit_status_from_string("converged").has_value());
}

TEST(FitSummary, FailsClosed) {
  const FitSummary s;
  EXPECT_EQ(s.status, FitStatus::not_run);
  EXPECT_FALSE(s.ok());
  EXPECT_FALSE(s.output_written);
}

}  // namespace
}  // namespace arcid
