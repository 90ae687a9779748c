// ankle-workspace — reproduces the dissertation's Tables 1–3 and Fig. 2 (sec. 2.1): the ranges
// of the sole point P_f and of the foot orientation over θdp ∈ [−40°, 30°], θie ∈ [−20°, 20°],
// the extended ranges under axis uncertainty (Isman & Inman ±1 SD, our choice: the seed gives no
// intervals), and the workspace surfaces. Deterministic: no trials.
//
// Outputs: workspace.csv (table, quantity, computed and seed min/max), surface.csv (P_f in the
// table axes and roll/pitch/yaw over a 2° input grid, Fig. 2), manifest.json.
#include <chrono>

#include "arcid/experiments/output.hpp"
#include "arcid/kinematics/ankle/workspace.hpp"
#include "experiments_list.hpp"

namespace arcid::exp {
namespace {

void add_ranges(CsvTable& t, const std::string& table, const char* names[3],
                const Interval* computed[3], const Interval* seed[3], const char* unit) {
  for (int i = 0; i < 3; ++i) {
    t.add(table).add(names[i]).add(unit).add(computed[i]->lo).add(computed[i]->hi);
    t.add(seed[i]->lo).add(seed[i]->hi);
    t.end_row();
  }
}

void run(const RunConfig& cfg, const MethodSet& /*methods*/, const std::filesystem::path& dir) {
  const auto start = std::chrono::steady_clock::now();
  if (cfg.rank != 0) return;  // deterministic and cheap: rank 0 alone
  const AnkleParameters nominal = AnkleParameters::dul_johnson();
  WorkspaceOptions options;
  if (cfg.quick) {
    options.input_step_deg = 2.0;
    options.uncertainty_levels = 3;
  }
  const AnkleWorkspace w = compute_ankle_workspace(nominal, options);
  const AnkleWorkspace s = seed_ankle_workspace();
  CsvTable t({"table", "quantity", "unit", "min", "max", "seed_min", "seed_max"});
  const char* xyz[3] = {"x", "y", "z"};
  const char* rpy[3] = {"roll", "pitch", "yaw"};
  const Interval* t1[3] = {&w.table1.x, &w.table1.y, &w.table1.z};
  const Interval* s1[3] = {&s.table1.x, &s.table1.y, &s.table1.z};
  const Interval* t2[3] = {&w.table2.roll, &w.table2.pitch, &w.table2.yaw};
  const Interval* s2[3] = {&s.table2.roll, &s.table2.pitch, &s.table2.yaw};
  const Interval* t3[3] = {&w.table3.x, &w.table3.y, &w.table3.z};
  const Interval* s3[3] = {&s.table3.x, &s.table3.y, &s.table3.z};
  add_ranges(t, "table1", xyz, t1, s1, "mm");
  add_ranges(t, "table2", rpy, t2, s2, "deg");
  add_ranges(t, "table3", xyz, t3, s3, "mm");
  t.add("axis_angles").add("knee_uaj").add("deg").add(w.knee_uaj_deg).add(w.knee_uaj_deg);
  t.add(s.knee_uaj_deg).add(s.knee_uaj_deg);
  t.end_row();
  t.add("axis_angles").add("uaj_stj").add("deg").add(w.uaj_stj_deg).add(w.uaj_stj_deg);
  t.add(s.uaj_stj_deg).add(s.uaj_stj_deg);
  t.end_row();
  write_file_atomic(dir / "workspace.csv", t.text());

  const AnkleModel model(nominal);
  const Eigen::Vector3d pf0 = model.p_f({0.0, 0.0});
  CsvTable surface(
      {"dp_deg", "ie_deg", "x_mm", "y_mm", "z_mm", "roll_deg", "pitch_deg", "yaw_deg"});
  for (double dp = nominal.dp_range.lo; dp <= nominal.dp_range.hi + 1e-9; dp += 2.0) {
    for (double ie = nominal.ie_range.lo; ie <= nominal.ie_range.hi + 1e-9; ie += 2.0) {
      const Eigen::Vector3d p = table_coordinates(model.p_f({dp, ie}) - pf0);
      const RollPitchYaw r = model.foot_rpy_deg({dp, ie});
      surface.add(dp).add(ie).add(p.x()).add(p.y()).add(p.z());
      surface.add(r.roll).add(r.pitch).add(r.yaw);
      surface.end_row();
    }
  }
  write_file_atomic(dir / "surface.csv", surface.text());
  const nlohmann::ordered_json details = {
      {"options",
       {{"input_step_deg", options.input_step_deg},
        {"uncertainty_levels", options.uncertainty_levels},
        {"uncertainty",
         "Isman & Inman ±1 SD: UAJ tilt ±4°, rotation ±7°; STJ elevation ±9°, "
         "deviation ±11° (the seed gives no intervals)"},
        {"model", "Dul & Johnson-derived instance of docs/kinematics.md §1.2-1.4, right foot"}}}};
  write_manifest(dir, "ankle-workspace", "dissertation Tables 1-3 and Fig. 2", cfg, 0, details,
                 {"workspace.csv", "surface.csv"},
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

}  // namespace

Experiment ankle_workspace_experiment() {
  return {"ankle-workspace",
          "dissertation Tables 1-3 and Fig. 2",
          "P_f position and foot orientation ranges, extended ranges, workspace surfaces",
          0,
          0,
          &run};
}

}  // namespace arcid::exp
