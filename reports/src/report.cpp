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
    std::string provenance =
        "Reproduces: " + manifest.value("reproduces", std::string("—")) + ". Seed " +
        manifest["seed"].dump() + ", " + manifest["trials"].dump() + " trials per cell, " +
        manifest["threads"].dump() + " threads, " + manifest.value("build_type", std::string("?")) +
        " build, revision " + manifest.value("git_revision", std::string("?")) + ", wall time " +
        fmt(manifest.value("wall_time_s", 0.0)) + " s.";
    doc.paragraph(provenance);
    if (manifest.contains("options") && !manifest["options"].empty()) {
      doc.code("options used: " + manifest["options"].dump(1));
    }
    const SectionContext ctx{dir, out / "figures", manifest, doc};
    if (renderer) {
      renderer->render(ctx);
    } else {
      render_generic_study(ctx);
    }
    ++files.sections;
  }
  files.markdown = out / "report.md";
  files.html = out / "index.html";
  write_text(files.markdown, doc.markdown());
  write_text(files.html, doc.html("arcid reproduction report"));
  return files;
}

}  // namespace arcid::reports
