#include "arcid/reports/report.hpp"

#include <algorithm>
#include <array>
#include <fstream>
#include <stdexcept>
#include <string_view>

#include "gnuplot.hpp"
#include "sections.hpp"

namespace arcid::reports {
namespace {

struct SectionRenderer {
  std::string_view experiment;
  std::string_view title;
  void (*render)(const SectionContext&);
};

// Sections in report order; an experiment folder with no renderer gets the generic summary.
constexpr std::array kSections{
    SectionRenderer{"fitter-comparison", "2D circle fitters: the dissertation's comparison",
                    &render_fitter_comparison},
    SectionRenderer{"noise-arc-sweep", "2D circle fitters against the KCR bound",
                    &render_noise_arc_sweep},
    SectionRenderer{"identification-simulated", "Ankle-axis identification on the model: Fig. 5",
                    &render_identification},
    SectionRenderer{"identification-experimental",
                    "Ankle-axis identification with the experimental protocol: Fig. 6",
                    &render_identification},
    SectionRenderer{"observability", "Observability of the identification and pose-set selection",
                    &render_observability},
    SectionRenderer{"axis-methods", "When is the arc method good enough? Axis methods compared",
                    &render_axis_methods},
    SectionRenderer{"ankle-workspace", "The ankle workspace: Tables 1-3 and Fig. 2",
                    &render_ankle_workspace},
    SectionRenderer{"robot-design", "The 2-DOF ankle robot: design check (sec. 3.3)",
                    &render_robot_design},
    SectionRenderer{"adversarial", "Adversarial inputs: every method on the corpus",
                    &render_adversarial},
    SectionRenderer{"mpi-scaling", "Scaling of a run over threads and MPI ranks",
                    &render_mpi_scaling},
    SectionRenderer{"benchmarks", "Speed of the fitters (arcid-bench)", &render_benchmarks},
};

nlohmann::json read_manifest(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ":0: cannot open file");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::runtime_error(path.string() + ": " + e.what());
  }
}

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

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace

ReportFiles write_report(const std::filesystem::path& in, const std::filesystem::path& out) {
  std::filesystem::create_directories(out / "figures");
  Document doc;
  ReportFiles files;
  files.figures = gnuplot_available();
  doc.heading(1, "arcid: reproduction report");
  doc.paragraph("Each section reads one experiment's output folder under " + in.string() +
                " (trials.csv, summary.csv, manifest.json) and sets its numbers beside the "
                "dissertation's where it has one. Re-rendering never reruns a fit.");
  if (!files.figures) doc.paragraph("gnuplot was not found: figures are omitted.");
  std::vector<std::filesystem::path> dirs;
  for (const auto& e : kSections) {
    if (std::filesystem::exists(in / e.experiment / "manifest.json")) {
      dirs.push_back(in / e.experiment);
    }
  }
  if (std::filesystem::is_directory(in)) {
    std::vector<std::filesystem::path> others;
    for (const auto& entry : std::filesystem::directory_iterator(in)) {
      if (std::filesystem::exists(entry.path() / "manifest.json") &&
          std::find(dirs.begin(), dirs.end(), entry.path()) == dirs.end()) {
        others.push_back(entry.path());
      }
    }
    std::sort(others.begin(), others.end());
    dirs.insert(dirs.end(), others.begin(), others.end());
  }
  for (const auto& dir : dirs) {
    const nlohmann::json manifest = read_manifest(dir / "manifest.json");
    const std::string name = manifest.value("experiment", dir.filename().string());
    const SectionRenderer* renderer = nullptr;
    for (const auto& s : kSections) {
      if (s.experiment == name) renderer = &s;
    }
    doc.heading(2, renderer ? std::string(renderer->title) + " (" + name + ")" : name);
    // The renderer writes its body and its summary; the section opens with the summary, then
    // the provenance, then the body.
    Document body;
    std::vector<std::string> summary;
    const SectionContext ctx{dir, out / "figures", manifest, body, summary};
    if (renderer) {
      renderer->render(ctx);
    } else {
      render_generic_study(ctx);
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
  write_text(files.markdown, doc.markdown());
  write_text(files.html, doc.html("arcid reproduction report"));
  return files;
}

}  // namespace arcid::reports
