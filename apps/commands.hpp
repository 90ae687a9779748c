// Subcommands of the `arcid` program. Each add_* function registers one subcommand on `app`;
// its callback stores the process exit code in `exit_code` (0 success, 1 a fit ran but its
// status is not ok, 2 bad usage or input). I/O and configuration errors are thrown as
// exceptions and turned into exit code 2 by main().
#pragma once

#include <CLI/CLI.hpp>

namespace arcid::cli {

void add_list_command(CLI::App& app, int& exit_code);
void add_fit2d_command(CLI::App& app, int& exit_code);
void add_fit3d_command(CLI::App& app, int& exit_code);
void add_identify_command(CLI::App& app, int& exit_code);
void add_ankle_command(CLI::App& app, int& exit_code);
void add_robot_command(CLI::App& app, int& exit_code);
void add_run_command(CLI::App& app, int& exit_code);
void add_reproduce_command(CLI::App& app, int& exit_code);
void add_report_command(CLI::App& app, int& exit_code);
void add_axis_command(CLI::App& app, int& exit_code);

}  // namespace arcid::cli
