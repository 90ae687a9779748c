#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>

#include "arcid/core/csv.hpp"
#include "arcid/core/residuals.hpp"
#include "arcid/fitters/observability.hpp"
#include "arcid/fitters/registry.hpp"
#include "arcid/fitters/two_axis_identification.hpp"
#include "arcid/interchange/json_codec.hpp"
#include "commands.hpp"
#include "method_args.hpp"
#include "option_checks.hpp"
#include "point_input.hpp"

namespace arcid::cli {

void add_fit3d_command(CLI::App& app, int& exit_code) {
  struct Args {
    std::string plane = "svd";
    std::string circle = "geometric3d";
    std::string input;  // empty: standard input unless it is a terminal
    PointInputArgs points;
    std::vector<std::string> plane_options;
    std::vector<std::string> circle_options;
    bool json = false;
  };
  static Args args;
  auto* cmd = app.add_subcommand("fit3d", "Fit a plane and a circle to 3D points (CSV rows x,y,z)");
  cmd->add_option("--plane", args.plane, "Plane method (see `arcid list`)")->capture_default_str();
  cmd->add_option("--circle", args.circle, "3D circle method (see `arcid list`)")
      ->capture_default_str();
  cmd->add_option("--input", args.input,
                  "CSV file, or - for standard input (the default when it is not a terminal)")
      ->check(non_empty());
  add_point_input_options(cmd, args.points);
  add_named_options(cmd, "--plane-option", args.plane_options, "plane method");
  add_named_options(cmd, "--circle-option", args.circle_options,
                    "3D circle method (projected:<m>: m's)");
  cmd->add_flag("--json", args.json, "Machine-readable output");
  cmd->callback([cmd, &exit_code] {
    const PlaneMethod* plane = &plane_method_arg(args.plane);
    const Circle3Method* circle = &circle3_method_arg(args.circle);
    const ConfiguredFit<PlaneFitFn> plane_fit =
        fit_with_option_args(*plane, args.plane_options, "--plane-option");
    const ConfiguredFit<Circle3FitFn> circle_fit =
        fit_with_option_args(*circle, args.circle_options, "--circle-option");
    if (!resolve_input(args.input)) {
      std::cerr << "arcid fit3d: no --input and standard input is a terminal\n" << cmd->help();
      exit_code = 2;
      return;
    }
    const Eigen::Matrix3Xd points = read_points3(args.input, csv_options(args.points));
    const Circle3Fit fit = circle_fit.fit(points, plane_fit.fit);
    const bool written = fit.summary.output_written;
    const double rms_residual = written ? rms(circle3_distances(points, fit.circle)) : kNaN;
    const Axis3 axis = written ? axis_from_circle(fit.circle, points) : Axis3{};
    // Identifiability of the result: the circle in space (6 parameters), and the seed's two
    // steps (plane eq. 10 with its scale gauge; centre eq. 11).
    const Observability circle_obs =
        written ? analyze_jacobian(circle3_jacobian(points, fit.circle)) : Observability{};
    const Observability plane_obs =
        written ? analyze_jacobian(plane_jacobian(points, fit.plane)) : Observability{};
    const Observability center_obs =
        written ? analyze_jacobian(constrained_center_jacobian(points, fit.circle))
                : Observability{};
    if (args.json) {
      const nlohmann::ordered_json out = {
          {"plane_method", plane->name},
          {"circle_method", circle->name},
          {"status", to_string(fit.summary.status)},
          {"message", fit.summary.message},
          {"plane",
           {{"normal", interchange::to_json_array(fit.plane.normal)},
            {"offset", fit.plane.offset}}},
          {"circle",
           {{"center", interchange::to_json_array(fit.circle.center)},
            {"normal", interchange::to_json_array(fit.circle.normal)},
            {"radius", fit.circle.radius}}},
          {"axis", interchange::axis_to_json(axis)},
          {"iterations", fit.summary.iterations},
          {"rms_residual", rms_residual},
          {"length_unit", length_unit_name(args.points)},
          {"observability",
           interchange::observability_to_json(circle_obs, interchange::kCircle3JacobianName)},
          {"plane_observability",
           interchange::observability_to_json(plane_obs, interchange::kPlaneJacobianName)},
          {"center_observability",
           interchange::observability_to_json(center_obs, interchange::kCenterJacobianName)},
          {"plane_options", options_json(plane_fit.fields)},
          {"circle_options", options_json(circle_fit.fields)}};
      std::cout << out.dump(2) << '\n';
    } else {
      std::cout.precision(12);
      const auto v = [](const Eigen::Vector3d& x) {
        std::ostringstream os;
        os.precision(12);
        os << x.x() << ", " << x.y() << ", " << x.z();
        return os.str();
      };
      std::cout << "plane method   " << plane->name << "\ncircle method  " << circle->name
                << "\nstatus         " << to_string(fit.summary.status) << " ("
                << fit.summary.message << ")\nplane normal   " << v(fit.plane.normal)
                << "\nplane offset   " << fit.plane.offset << "\ncentre         "
                << v(fit.circle.center) << "\nradius         " << fit.circle.radius
                << "\nunit           " << length_unit_name(args.points) << "\naxis direction "
                << v(axis.direction) << "\niterations     " << fit.summary.iterations
                << "\nrms residual   " << rms_residual << "\nobservability  rank "
                << circle_obs.rank << " of 6, O4 " << circle_obs.o4 << ", condition "
                << circle_obs.condition_number << " (plane step rank " << plane_obs.rank
                << " of 4: the scale gauge)\n";
    }
    exit_code = fit.summary.ok() ? 0 : 1;
  });
}

}  // namespace arcid::cli
