// `arcid robot tune`: the D1, D2 settings that align the robot's axes with a patient's.
#include <iomanip>
#include <iostream>
#include <stdexcept>

#include "arcid/core/units.hpp"
#include "arcid/interchange/json_codec.hpp"
#include "arcid/kinematics/ankle/model.hpp"
#include "arcid/kinematics/robot/patient_axes_input.hpp"
#include "arcid/kinematics/robot/tuning.hpp"
#include "option_checks.hpp"
#include "read_json.hpp"
#include "robot_common.hpp"

namespace arcid::cli {
namespace {


struct TuneArgs {
  DesignArgs design;
  std::string axes;
  std::string frame;
  bool ankle_model = false;
  std::string units = "mm";
  bool no_clamp = false;
  bool keep_foot_direction = false;
};

// Runs `f`, prefixing a std::invalid_argument's message with the file it concerns.
template <typename F>
auto about(const std::string& path, F f, const char* hint = "") {
  try {
    return f();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path + ": " + e.what() + hint);
  }
}

PatientAxes patient_from(const TuneArgs& a) {
  if (a.ankle_model) return patient_axes_from_ankle_model(AnkleModel{});
  const auto document = read_json_file(a.axes);
  MeasuredPatientAxes m = about(a.axes, [&] {
    return interchange::patient_axes_from_json(document, *length_unit_from_string(a.units));
  });
  if (!a.frame.empty()) {
    const auto frame = read_json_file(a.frame);
    about(a.frame, [&] {
      interchange::set_sole_frame_from_json(m, frame);
      return 0;
    });
  }
  return about(
      a.axes, [&] { return patient_axes_in_sole_frame(m); },
      " (in the file's \"frame\" block, or with --frame FILE)");
}

void print_tuning(const RobotTuning& t, const RobotGeometry& g, const DesignCheckOptions& o) {
  std::cout << std::setprecision(4) << "status      " << to_string(t.status) << " (" << t.message
            << ")\n";
  if (!t.output_written) return;
  std::cout << "D1          " << t.d1 << " m (exact " << t.d1_exact << ", range [" << g.d1_range.lo
            << ", " << g.d1_range.hi << "])\n"
            << "D2          " << t.d2 << " m (exact " << t.d2_exact << ", range [" << g.d2_range.lo
            << ", " << g.d2_range.hi << "])\n"
            << "foot        turned " << t.foot_rotation * kDegreesPerRadian
            << " deg about the vertical, slid " << t.foot_offset.x() << " m along x_p\n"
            << "UAJ         " << t.uaj.angle * kDegreesPerRadian << " deg, distance " << t.uaj.distance
            << " m (max " << t.uaj.max_distance << " m)\n"
            << "STJ         " << t.stj.angle * kDegreesPerRadian << " deg, distance " << t.stj.distance
            << " m (max " << t.stj.max_distance << " m)\n\n"
            << "design check at this setting:\n";
  print_design(std::cout, t.design, with_settings(g, t.d1, t.d2), o);
}

}  // namespace

void add_robot_tune_command(CLI::App& robot, int& exit_code) {
  static TuneArgs args;
  auto* tune = robot.add_subcommand(
      "tune", "D1, D2 settings that align the robot's axes with a patient's identified axes");
  add_design_options(tune, args.design);
  auto* axes_opt =
      tune->add_option("--axes", args.axes,
                       "JSON with \"axes\": {\"uaj\", \"stj\"} (arcid identify --json) and the "
                       "sole frame (\"frame\": sole_T_input or heel/toe/medial landmarks)")
          ->check(non_empty());
  auto* model_opt = tune->add_flag("--ankle-model", args.ankle_model,
                                   "Use the default (Dul & Johnson) ankle model's axes instead");
  axes_opt->excludes(model_opt);
  tune->add_option("--frame", args.frame,
                   "JSON with the sole frame of --axes: {\"sole_T_input\": 4x4 rows} or "
                   "{\"heel\", \"toe\", \"medial\"} points in the axes' frame and unit")
      ->check(non_empty())
      ->needs(axes_opt);
  tune->add_option("--units", args.units,
                   "Length unit of the axes file when it names none (mm, m or in)")
      ->capture_default_str()
      ->check(CLI::IsMember({"mm", "m", "in"}));
  tune->add_flag("--keep-foot-direction", args.keep_foot_direction,
                 "Do not turn the foot to make its malleolar line parallel to R1");
  tune->add_flag("--no-clamp", args.no_clamp, "Keep settings outside the adjustable ranges");
  tune->callback([&exit_code] {
    if (args.axes.empty() && !args.ankle_model) {
      throw std::invalid_argument("robot tune needs --axes FILE or --ankle-model");
    }
    const RobotGeometry g = geometry_from_reading(args.design.reading);
    const PatientAxes patient = patient_from(args);
    TuningOptions o;
    o.clamp_to_ranges = !args.no_clamp;
    o.rotate_foot_to_uaj = !args.keep_foot_direction;
    o.design = design_options_from(args.design);
    const RobotTuning t = tune_robot(g, patient, o);
    if (args.design.json) {
      const std::string input = args.ankle_model ? "ankle model (Dul & Johnson)" : args.axes;
      std::cout << interchange::tuning_to_json(t, input, g, patient, o.design).dump(2) << '\n';
    } else {
      print_tuning(t, g, o.design);
    }
    exit_code = t.status == TuningStatus::ok ? 0 : 1;
  });
}

}  // namespace arcid::cli
