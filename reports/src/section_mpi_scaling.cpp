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
  ctx.doc.paragraph(ctx.manifest.value("outputs_identical", false)
                        ? "trials.csv and summary.csv were byte-identical in every configuration."
                        : "WARNING: the outputs differed between configurations.");
}

}  // namespace arcid::reports
