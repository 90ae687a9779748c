// The report's sections: found by the experiment's name, shown in the run's order (the
// "position" each manifest records), whatever the folder names or the section list's order.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "arcid/experiments/experiment.hpp"
#include "arcid/reports/report.hpp"
#include "sections.hpp"

namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_text(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

// The level-2 headings of report.md, in order.
std::vector<std::string> section_headings(const std::string& markdown) {
  std::vector<std::string> headings;
  std::size_t at = 0;
  while ((at = markdown.find("\n## ", at)) != std::string::npos) {
    const std::size_t end = markdown.find('\n', at + 1);
    headings.push_back(markdown.substr(at + 4, end - at - 4));
    at = end;
  }
  return headings;
}

}  // namespace

TEST(ReportSections, EveryRegisteredExperimentHasItsOwnSection) {
  for (const auto& e : arcid::exp::experiments()) {
    const auto* section = arcid::reports::find_section(e.name);
    ASSERT_NE(section, nullptr) << e.name;
    EXPECT_EQ(section->experiment, e.name);
  }
  std::set<std::string_view> names;
  for (const auto& s : arcid::reports::sections()) {
    EXPECT_TRUE(names.insert(s.experiment).second) << s.experiment << " registered twice";
  }
  EXPECT_EQ(arcid::reports::find_section("no-such-experiment"), nullptr);
}

TEST(ReportSections, ManifestRecordsTheRegistryPosition) {
  const fs::path dir = fs::temp_directory_path() / ("arcid_position_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const auto registry = arcid::exp::experiments();
  const auto& last = registry.back();
  arcid::exp::write_manifest(dir, arcid::exp::ManifestHeader{std::string(last.name), "r"}, {}, {},
                             0.0);
  auto manifest = nlohmann::json::parse(read_text(dir / "manifest.json"));
  EXPECT_EQ(manifest.at("position").get<std::size_t>(), registry.size() - 1);
  // Not a registered experiment: no position (the report puts it after the experiments).
  arcid::exp::write_manifest(dir, arcid::exp::ManifestHeader{"benchmarks", "r"}, {}, {}, 0.0);
  manifest = nlohmann::json::parse(read_text(dir / "manifest.json"));
  EXPECT_FALSE(manifest.contains("position"));
  fs::remove_all(dir);
}

// Folder names, the section list and the run's order all differ: the report follows the run's
// order, then the outputs without a position by folder name. Unregistered outputs get a line
// saying so, naming their files.
TEST(ReportSections, FollowTheRunsOrderNotFolderNames) {
  const fs::path in = fs::temp_directory_path() / ("arcid_order_" + std::to_string(::getpid()));
  fs::remove_all(in);
  const auto manifest = [&](const std::string& folder, const std::string& experiment,
                            const std::string& position) {
    write_text(in / folder / "manifest.json",
               "{\"experiment\": \"" + experiment + "\"" +
                   (position.empty() ? "" : ", \"position\": " + position) +
                   ", \"files\": [\"table.csv\"]}\n");
  };
  manifest("a", "third", "2");
  manifest("b", "first", "0");
  manifest("c", "second", "1");
  manifest("d", "unordered-late", "");
  manifest("0", "unordered-early", "");
  const auto files = arcid::reports::write_report(in, in / "report");
  EXPECT_EQ(files.sections, 5);
  const std::string md = read_text(files.markdown);
  const std::vector<std::string> expected{"first", "second", "third", "unordered-early",
                                          "unordered-late"};
  EXPECT_EQ(section_headings(md), expected);
  EXPECT_NE(md.find("Output of third: no section of this report renders it."), std::string::npos);
  EXPECT_NE(md.find("Its files: table.csv."), std::string::npos);
  fs::remove_all(in);
}
