// `arcid ankle workspace`: the ankle model's workspace tables (seed Tables 1-3) and the angles
// between its axes, each beside the seed's value.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "arcid/kinematics/ankle/workspace.hpp"
#include "commands.hpp"
#include "option_checks.hpp"

namespace arcid::cli {
namespace {

using Json = nlohmann::ordered_json;

Json range_json(const Interval& r) { return Json::array({r.lo, r.hi}); }

Json positions_json(const PositionRanges& r) {
  return Json{{"x", range_json(r.x)}, {"y", range_json(r.y)}, {"z", range_json(r.z)}};
}

Json workspace_json(const AnkleWorkspace& w) {
  return Json{{"table1", positions_json(w.table1)},
              {"table2", Json{{"roll", range_json(w.table2.roll)},
                              {"pitch", range_json(w.table2.pitch)},
                              {"yaw", range_json(w.table2.yaw)}}},
              {"table3", positions_json(w.table3)},
              {"axis_angles", Json{{"knee_uaj", w.knee_uaj_deg}, {"uaj_stj", w.uaj_stj_deg}}}};
}

void print_row(const char* name, const Interval& computed, const Interval& seed, int decimals) {
  std::printf("  %-6s %9.*f (%7.*f)   %9.*f (%7.*f)\n", name, decimals, computed.lo, decimals,
              seed.lo, decimals, computed.hi, decimals, seed.hi);
}

void print_text(const AnkleWorkspace& w, const AnkleWorkspace& s, double sd) {
  std::printf(
      "Ankle workspace: Dul & Johnson-derived 2R model (docs/kinematics.md §1.2-1.4), right foot,\n"
      "L = 450 mm [ASSUMP], theta_dp in [-40, 30] deg, theta_ie in [-20, 20] deg.\n"
      "Computed value, seed value in parentheses.\n\n");
  std::printf("Table 1: range of P_f (mm; X anterior, Y medial, Z up; from standing)\n");
  std::printf("                min   (seed)            max   (seed)\n");
  print_row("X", w.table1.x, s.table1.x, 2);
  print_row("Y", w.table1.y, s.table1.y, 2);
  print_row("Z", w.table1.z, s.table1.z, 2);
  std::printf("\nTable 2: foot orientation (deg; R = Rz(yaw) Ry(pitch) Rx(roll), knee frame)\n");
  std::printf("                min   (seed)            max   (seed)\n");
  print_row("roll", w.table2.roll, s.table2.roll, 3);
  print_row("pitch", w.table2.pitch, s.table2.pitch, 3);
  print_row("yaw", w.table2.yaw, s.table2.yaw, 3);
  std::printf("\nTable 3: range of P_f under axis uncertainty (mm)\n");
  std::printf("                min   (seed)            max   (seed)\n");
  print_row("X", w.table3.x, s.table3.x, 2);
  print_row("Y", w.table3.y, s.table3.y, 2);
  print_row("Z", w.table3.z, s.table3.z, 2);
  std::printf(
      "  Uncertainty: axis directions within +/-%g SD of Isman & Inman (UAJ tilt 4, rotation 7;\n"
      "  STJ elevation 9, deviation 11 deg per SD), axis points fixed. The seed's Table 3 is NOT\n"
      "  reproduced: it gives no intervals; with fixed axis points |dP_f| <= 42.8 mm for any\n"
      "  directions, below its X min -67.6 mm; and its Y range [-4.55, 53.4] excludes its own\n"
      "  Table 1 range [-19.6, 22.0], so its uncertainty set cannot contain the nominal model.\n",
      sd);
  std::printf("\nAngles between axes (deg)\n");
  std::printf("  knee-UAJ %9.3f (%5.2f)\n  UAJ-STJ  %9.3f (%5.2f)\n", w.knee_uaj_deg,
              s.knee_uaj_deg, w.uaj_stj_deg, s.uaj_stj_deg);
}

}  // namespace

void add_ankle_command(CLI::App& app, int& exit_code) {
  struct Args {
    bool json = false;
    double uncertainty_sd = 1.0;
  };
  static Args args;
  auto* ankle = app.add_subcommand("ankle", "The 2-axis ankle model");
  ankle->require_subcommand(1);
  auto* workspace =
      ankle->add_subcommand("workspace", "Workspace tables 1-3 and axis angles, beside the seed's");
  workspace->add_flag("--json", args.json, "Machine-readable output");
  workspace
      ->add_option("--uncertainty-sd", args.uncertainty_sd,
                   "Table 3: half-width of the axis-angle box in Isman & Inman SDs")
      ->capture_default_str()
      ->check(number_in(0.0, 10.0));
  workspace->callback([&exit_code] {
    WorkspaceOptions options;
    options.uncertainty = AnkleUncertainty::isman_inman(args.uncertainty_sd);
    const AnkleWorkspace computed =
        compute_ankle_workspace(AnkleParameters::dul_johnson(), options);
    const AnkleWorkspace seed = seed_ankle_workspace();
    if (args.json) {
      Json out = workspace_json(computed);
      out["seed"] = workspace_json(seed);
      std::cout << out.dump(2) << '\n';
    } else {
      print_text(computed, seed, args.uncertainty_sd);
    }
    exit_code = 0;
  });
}

}  // namespace arcid::cli
