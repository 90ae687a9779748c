#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "arcid/core/csv.hpp"
#include "arcid/core/residuals.hpp"
#include "arcid/fitters/registry.hpp"
#include "arcid/interchange/json_codec.hpp"
#include "commands.hpp"
#include "method_args.hpp"
#include "option_checks.hpp"
#include "point_input.hpp"

namespace arcid::cli {

void add_fit2d_command(CLI::App& app, int& exit_code) {
  struct Args {
    std::string method;
    std::string input;  // empty: standard input unless it is a terminal
    PointInputArgs points;
    std::vector<std::string> options;
    bool json = false;
  };
  static Args args;
  auto* cmd = app.add_subcommand("fit2d", "Fit a circle to 2D points (CSV rows x,y)");
  cmd->add_option("--method", args.method, "Method name (see `arcid list`)")->required();
  cmd->add_option("--input", args.input,
                  "CSV file, or - for standard input (the default when it is not a terminal)")
      ->check(non_empty());
  add_point_input_options(cmd, args.points);
  add_named_options(cmd, "--option", args.options, "method");
  cmd->add_flag("--json", args.json, "Machine-readable output");
  cmd->callback([cmd, &exit_code] {
    const Circle2Method* method = &circle2_method_arg(args.method);
    const ConfiguredFit<Circle2FitFn> configured =
        fit_with_option_args(*method, args.options, "--option");
    if (!resolve_input(args.input)) {
      std::cerr << "arcid fit2d: no --input and standard input is a terminal\n" << cmd->help();
      exit_code = 2;
      return;
    }
    const Eigen::Matrix2Xd points = read_points2(args.input, csv_options(args.points));
    const Circle2Fit fit = configured.fit(points);
    const double rms_residual =
        fit.summary.output_written ? rms(circle_residuals(points, fit.circle)) : kNaN;
    if (args.json) {
      const nlohmann::ordered_json out = {{"method", method->name},
                                          {"status", to_string(fit.summary.status)},
                                          {"message", fit.summary.message},
                                          {"center", interchange::to_json_array(fit.circle.center)},
                                          {"radius", fit.circle.radius},
                                          {"iterations", fit.summary.iterations},
                                          {"rms_residual", rms_residual},
                                          {"length_unit", length_unit_name(args.points)},
                                          {"options", options_json(configured.fields)}};
      std::cout << out.dump(2) << '\n';
    } else {
      std::cout.precision(12);
      std::cout << "method      " << method->name << "\nstatus      "
                << to_string(fit.summary.status) << " (" << fit.summary.message << ")\n"
                << "center      " << fit.circle.center.x() << ", " << fit.circle.center.y()
                << "\nradius      " << fit.circle.radius << "\nunit        "
                << length_unit_name(args.points) << "\niterations  " << fit.summary.iterations
                << "\nrms resid.  " << rms_residual << '\n';
    }
    exit_code = fit.summary.ok() ? 0 : 1;
  });
}

}  // namespace arcid::cli
