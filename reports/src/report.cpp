#include "arcid/reports/report.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string_view>
#include <tuple>
#include <vector>

#include "arcid/core/file_io.hpp"
#include "gnuplot.hpp"
#include "sections.hpp"

namespace arcid::reports {
namespace {

#define ARCID_LIST_SECTION(experiment, stem, title) Section{experiment, title, &render_##stem},
constexpr std::array kSections{ARCID_REPORT_SECTIONS(ARCID_LIST_SECTION)};
#undef ARCID_LIST_SECTION

nlohmann::json read_manifest(const std::filesystem::path& path) {
  if (const std::string why = open_failure_reason(path); !why.empty()) {
    throw std::runtime_error("cannot open " + path.string() + " (" + why + ")");
  }
  std::ifstream in(path);
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::runtime_error(path.string() + ": " + e.what());
  }
}

// What `arcid report --in` needs, for the error when a folder holds none of it.
constexpr const char* kExpectedInput =
    "expected a folder holding one folder per experiment, each with a manifest.json (the --out "
    "of `arcid reproduce`, or the parent of `arcid run --out` folders)";

// The section header: only the fields that mean something for this kind of output (a Monte
// Carlo study has a seed, trials per cell and threads; a benchmark or a deterministic table
// does not), and only those the manifest records.
std::string provenance(const nlohmann::json& m) {
  std::vector<std::string> parts;
  if (m.contains("reproduces"))
    parts.push_back("Reproduces: " + m["reproduces"].get<std::string>());
  const bool monte_carlo = m.contains("scenarios") && m.value("trials", 0) > 0;
  if (monte_carlo) {
    parts.push_back("seed " + m["seed"].dump() + ", " + m["trials"].dump() + " trials per cell, " +
                    m["threads"].dump() + " threads" +
                    (m.value("ranks", 1) > 1 ? " × " + m["ranks"].dump() + " ranks" : ""));
  }
  if (m.contains("build_type") && m.contains("git_revision")) {
    parts.push_back(m["build_type"].get<std::string>() + " build, revision " +
                    m["git_revision"].get<std::string>());
  }
  if (m.value("wall_time_s", 0.0) > 0.0) {
    parts.push_back("wall time " + fmt(m["wall_time_s"].get<double>()) + " s");
  }
  std::string text;
  for (std::size_t k = 0; k < parts.size(); ++k) text += (k ? "; " : "") + parts[k];
  return text + ".";
}
}  // namespace

std::span<const Section> sections() { return kSections; }

const Section* find_section(std::string_view experiment) {
  for (const auto& s : kSections) {
    if (s.experiment == experiment) return &s;
  }
  return nullptr;
}

ReportFiles write_report(const std::filesystem::path& in, const std::filesystem::path& out) {
  if (!std::filesystem::is_directory(in)) {
    throw std::invalid_argument(in.string() + " is not a folder: " + kExpectedInput);
  }
  if (std::filesystem::exists(in / "manifest.json")) {
    throw std::invalid_argument(in.string() +
                                " is one experiment's output folder: " + kExpectedInput);
  }
  Document doc;
  ReportFiles files;
  files.figures = gnuplot_available();
  doc.heading(1, "arcid: reproduction report");
  doc.paragraph("Each section reads one experiment's output folder under " + in.string() +
                " (trials.csv, summary.csv, manifest.json) and sets its numbers beside the "
                "dissertation's where it has one. Re-rendering never reruns a fit.");
  if (!files.figures) doc.paragraph("gnuplot was not found: figures are omitted.");
  // Sections in the run's order: an experiment's manifest records its place in the experiment
  // registry ("position"); outputs without one (the benchmarks, the scaling measurement, a
  // folder of an older version) follow, by folder name.
  struct Output {
    std::filesystem::path dir;
    nlohmann::json manifest;
    std::int64_t position;
  };
  std::vector<Output> outputs;
  for (const auto& entry : std::filesystem::directory_iterator(in)) {
    if (!std::filesystem::exists(entry.path() / "manifest.json")) continue;
    nlohmann::json manifest = read_manifest(entry.path() / "manifest.json");
    const auto position = manifest.contains("position") && manifest["position"].is_number_integer()
                              ? manifest["position"].get<std::int64_t>()
                              : std::numeric_limits<std::int64_t>::max();
    outputs.push_back({entry.path(), std::move(manifest), position});
  }
  std::sort(outputs.begin(), outputs.end(), [](const Output& a, const Output& b) {
    return std::tie(a.position, a.dir) < std::tie(b.position, b.dir);
  });
  if (outputs.empty()) {
    throw std::invalid_argument(in.string() + " holds no experiment output: " + kExpectedInput);
  }
  std::filesystem::create_directories(out / "figures");
  for (const auto& [dir, manifest, position] : outputs) {
    const std::string name = manifest.value("experiment", dir.filename().string());
    const Section* section = find_section(name);
    doc.heading(2, section ? std::string(section->title) + " (" + name + ")" : name);
    // The renderer writes its body and its summary; the section opens with the summary, then
    // the provenance, then the body.
    Document body;
    std::vector<std::string> summary;
    const SectionContext ctx{dir, out / "figures", manifest, body, summary};
    if (section) {
      section->render(ctx);
    } else {
      render_generic(ctx);
    }
    if (!summary.empty()) doc.summary(summary);
    doc.paragraph(provenance(manifest));
    if (manifest.contains("options") && !manifest["options"].empty()) {
      doc.code("options used: " + manifest["options"].dump(1));
    }
    doc.append(body);
    ++files.sections;
  }
  files.markdown = out / "report.md";
  files.html = out / "index.html";
  write_file_atomic(files.markdown, doc.markdown());
  write_file_atomic(files.html, doc.html("arcid reproduction report"));
  return files;
}

}  // namespace arcid::reports
