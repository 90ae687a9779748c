// Report section of mpi-scaling (scripts/measure_scaling.sh): wall time of one run over threads
// and MPI ranks on this machine, and whether the outputs were byte-identical.
#include "sections.hpp"

namespace arcid::reports {

void render_mpi_scaling(const SectionContext& ctx) {
  const Table t = Table::read(ctx.dir / "scaling.csv");
  const double base = t.rows() > 0 ? t.number(0, "wall_s") : 0.0;
  std::vector<std::vector<std::string>> rows;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    rows.push_back(
        {t.at(r, "configuration"), fmt(t.number(r, "wall_s")), fmt(base / t.number(r, "wall_s"))});
  }
  ctx.doc.table({"configuration", "wall time (s)", "speed-up"}, rows,
                "One noise-arc-sweep run (" + ctx.manifest.value("command", std::string()) +
                    ") on a " + std::to_string(ctx.manifest.value("cores", 0)) + "-core machine.");
  const bool identical = ctx.manifest.value("outputs_identical", false);
  ctx.doc.paragraph(identical
                        ? "trials.csv and summary.csv were byte-identical in every configuration."
                        : "WARNING: the outputs differed between configurations.");
  std::string sizing;
  if (ctx.manifest.contains("startup_fraction")) {
    sizing = "Start-up (a 1-trial run: " + fmt(ctx.manifest.value("startup_s", 0.0)) + " s) is " +
             fmt(100.0 * ctx.manifest.value("startup_fraction", 0.0), 2) + " % of the 1-thread run";
  }
  std::string load;
  if (ctx.manifest.contains("load_average_before")) {
    load = "load average (1, 5, 15 min) " +
           ctx.manifest.value("load_average_before", std::string()) + " before, " +
           ctx.manifest.value("load_average_after", std::string()) +
           " after: a speed-up needs idle cores, so read it against the load";
  }
  if (!sizing.empty() || !load.empty()) {
    ctx.doc.paragraph(sizing + (sizing.empty() || load.empty() ? "" : "; ") + load + ".");
  }
  std::string best;
  for (std::size_t r = 1; r < t.rows(); ++r) {
    best += (r > 1 ? ", " : "") + t.at(r, "configuration") + " " +
            fmt(base / t.number(r, "wall_s")) + "×";
  }
  ctx.summary = {"Wall time of one noise-arc-sweep run over threads and MPI ranks on this machine.",
                 "Speed-up against 1 thread: " + (best.empty() ? std::string("—") : best) + ".",
                 identical ? "The outputs were byte-identical in every configuration."
                           : "The outputs differed between configurations."};
}

}  // namespace arcid::reports
