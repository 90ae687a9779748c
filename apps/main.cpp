// arcid: identify circles, planes and rotation axes from measured points.
#include <exception>
#include <iostream>

#include <string>

#include "arcid/experiments/version.hpp"
#include "arcid/fitters/solver_logging.hpp"
#include "commands.hpp"
#include "process_group.hpp"

namespace {

int run(int argc, char** argv) {
  CLI::App app{"arcid: circle, plane and rotation-axis identification from measured points"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "arcid " + std::string(arcid::exp::version()) + " (revision " +
                                        std::string(arcid::exp::git_revision()) + ", " +
                                        std::string(arcid::exp::build_type()) + " build)");
  int exit_code = 0;
  arcid::cli::add_list_command(app, exit_code);
  arcid::cli::add_fit2d_command(app, exit_code);
  arcid::cli::add_fit3d_command(app, exit_code);
  arcid::cli::add_identify_command(app, exit_code);
  arcid::cli::add_axis_command(app, exit_code);
  arcid::cli::add_ankle_command(app, exit_code);
  arcid::cli::add_robot_command(app, exit_code);
  arcid::cli::add_run_command(app, exit_code);
  arcid::cli::add_reproduce_command(app, exit_code);
  arcid::cli::add_report_command(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" with exit code 0; every real usage error is exit 2.
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const std::exception& e) {
    std::cerr << "arcid: " << e.what() << '\n';
    return 2;
  }
  return exit_code;
}

}  // namespace

int main(int argc, char** argv) {
  arcid::quiet_solver_warnings();
  arcid::cli::init_process_group(argc, argv);
  const int rc = run(argc, argv);
  arcid::cli::finalize_process_group();
  return rc;
}
