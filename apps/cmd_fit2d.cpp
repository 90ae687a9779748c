#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "arcid/core/csv.hpp"
#include "arcid/core/residuals.hpp"
#include "arcid/fitters/registry.hpp"
#include "commands.hpp"
#include "json_io.hpp"
#include "method_args.hpp"

namespace arcid::cli {

void add_fit2d_command(CLI::App& app, int& exit_code) {
  struct Args {
    std::string method;
    std::string input = "-";
    bool json = false;
  };
  static Args args;
  auto* cmd = app.add_subcommand("fit2d", "Fit a circle to 2D points (CSV rows x,y)");
  cmd->add_option("--method", args.method, "Method name (see `arcid list`)")->required();
  cmd->add_option("--input", args.input, "CSV file, or - for standard input")
      ->capture_default_str();
  cmd->add_flag("--json", args.json, "Machine-readable output");
  cmd->callback([&exit_code] {
    const Circle2Method* method = &circle2_method_arg(args.method);
    const Eigen::Matrix2Xd points = read_points2(args.input);
    const Circle2Fit fit = method->fit(points);
    const double rms_residual =
        fit.summary.output_written ? rms(circle_residuals(points, fit.circle)) : kNaN;
    if (args.json) {
      const nlohmann::ordered_json out = {
          {"method", method->name},         {"status", to_string(fit.summary.status)},
          {"message", fit.summary.message}, {"center", to_json_array(fit.circle.center)},
          {"radius", fit.circle.radius},    {"iterations", fit.summary.iterations},
          {"rms_residual", rms_residual}};
      std::cout << out.dump(2) << '\n';
    } else {
      std::cout.precision(12);
      std::cout << "method      " << method->name << "\nstatus      "
                << to_string(fit.summary.status) << " (" << fit.summary.message << ")\n"
                << "center      " << fit.circle.center.x() << ", " << fit.circle.center.y()
                << "\nradius      " << fit.circle.radius << "\niterations  "
                << fit.summary.iterations << "\nrms resid.  " << rms_residual << '\n';
    }
    exit_code = fit.summary.ok() ? 0 : 1;
  });
}

}  // namespace arcid::cli
