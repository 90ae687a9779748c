#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "arcid/experiments/experiment.hpp"
#include "csv_rows.hpp"

namespace arcid::exp {
namespace {

namespace fs = std::filesystem;

// Runs identification-simulated on two trials with only the named 2D fitters and returns its
// summary.csv. The method list is a local vector, gone when the call returns.
std::string run_with(const std::vector<std::string_view>& names, const fs::path& dir) {
  std::vector<Circle2Method> chosen;
  for (const auto name : names) chosen.push_back(*find_circle2_method(name));
  RunConfig cfg;
  cfg.trials = 2;
  cfg.threads = 1;
  cfg.progress = false;
  const Experiment& e = *find_experiment("identification-simulated");
  e.run(cfg, MethodSet{chosen}, dir);
  return test::read_text_file(dir / "summary.csv");
}

// Two studies in one process with different method sets: each compares its own methods (the
// second must neither reuse the first's pipelines nor read its freed method list).
TEST(IdentificationStudy, EachStudyUsesItsOwnMethodSet) {
  const fs::path base = fs::temp_directory_path() / ("arcid_ident_" + std::to_string(::getpid()));
  const std::string first = run_with({"kasa"}, base / "first");
  const std::string second = run_with({"hyper", "riemann"}, base / "second");
  EXPECT_NE(first.find(",svd+projected:kasa,"), std::string::npos) << first;
  EXPECT_EQ(first.find("projected:hyper"), std::string::npos) << first;
  EXPECT_NE(second.find(",svd+projected:hyper,"), std::string::npos) << second;
  EXPECT_NE(second.find(",svd+projected:riemann,"), std::string::npos) << second;
  EXPECT_EQ(second.find("projected:kasa"), std::string::npos) << second;
  for (const auto& s : {first, second}) {
    EXPECT_NE(s.find(",lm+constrained,"), std::string::npos);
    EXPECT_NE(s.find(",svd+geometric3d,"), std::string::npos);
  }
  fs::remove_all(base);
}

}  // namespace
}  // namespace arcid::exp
