// arcid: identify circles, planes and rotation axes from measured points.
#include <exception>
#include <iostream>

#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"arcid: circle, plane and rotation-axis identification from measured points"};
  app.require_subcommand(1);
  int exit_code = 0;
  arcid::cli::add_list_command(app, exit_code);
  arcid::cli::add_fit2d_command(app, exit_code);
  arcid::cli::add_ankle_command(app, exit_code);
  arcid::cli::add_robot_command(app, exit_code);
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
