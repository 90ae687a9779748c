// `arcid identify`: the two ankle axes (UAJ, STJ) and their D-H chain from two arcs.
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "arcid/core/csv.hpp"
#include "arcid/core/units.hpp"
#include "arcid/fitters/registry.hpp"
#include "arcid/fitters/two_axis_identification.hpp"
#include "arcid/interchange/json_codec.hpp"
#include "commands.hpp"
#include "method_args.hpp"
#include "option_checks.hpp"
#include "point_input.hpp"

namespace arcid::cli {
namespace {

std::string vector_text(const Eigen::Vector3d& x) {
  std::ostringstream os;
  os.precision(8);
  os << "(" << x.x() << ", " << x.y() << ", " << x.z() << ")";
  return os.str();
}

void print_identification(const TwoAxisIdentification& id, std::string_view plane,
                          std::string_view circle, const std::string& unit) {
  std::cout.precision(8);
  std::cout << "status    " << to_string(id.summary.status) << " (" << id.summary.message
            << ")\nmethods   plane " << plane << ", circle " << circle << "\nunit      " << unit
            << "\nUAJ       point " << vector_text(id.uaj.axis.point) << " direction "
            << vector_text(id.uaj.axis.direction) << " (±" << id.uaj.direction_sd * kDegreesPerRadian
            << "°)\nSTJ       point " << vector_text(id.stj.axis.point) << " direction "
            << vector_text(id.stj.axis.direction) << " (±" << id.stj.direction_sd * kDegreesPerRadian
            << "°)\nangle     " << id.angle * kDegreesPerRadian << "° ± " << id.angle_sd * kDegreesPerRadian
            << "°\ndistance  " << id.distance << " ± " << id.distance_sd << " ("
            << to_string(id.common_normal.kind) << ")\n";
  const char* names[] = {"UAJ->STJ", "STJ->mark"};
  for (std::size_t r = 0; r < 2; ++r) {
    const DhParameters& p = id.dh[r];
    const DhParameters& s = id.dh_sd[r];
    std::cout << "D-H " << names[r] << "  theta " << p.theta * kDegreesPerRadian << "° ± " << s.theta * kDegreesPerRadian
              << "°, d " << p.d << " ± " << s.d << ", a " << p.a << " ± " << s.a << ", alpha "
              << p.alpha * kDegreesPerRadian << "° ± " << s.alpha * kDegreesPerRadian << "°\n";
  }
  std::cout << "O4        UAJ " << id.uaj.observability.o4 << ", STJ " << id.stj.observability.o4
            << '\n';
}

}  // namespace

void add_identify_command(CLI::App& app, int& exit_code) {
  struct Args {
    std::string dp;
    std::string ie;
    std::string plane = "svd";
    std::string circle = "geometric3d";
    int neutral_index = -1;
    PointInputArgs points;
    bool json = false;
  };
  static Args args;
  auto* cmd = app.add_subcommand(
      "identify",
      "Identify the two ankle axes (UAJ, STJ) and their D-H chain from two arcs of one marker");
  cmd->add_option("--dp", args.dp, "CSV x,y,z: dorsi/plantarflexion arc (STJ fixed)")
      ->required()
      ->check(non_empty());
  cmd->add_option("--ie", args.ie, "CSV x,y,z: inversion/eversion arc (UAJ fixed)")
      ->required()
      ->check(non_empty());
  cmd->add_option("--plane", args.plane, "Plane method (see `arcid list`)")->capture_default_str();
  cmd->add_option("--circle", args.circle, "3D circle method (see `arcid list`)")
      ->capture_default_str();
  cmd->add_option("--neutral-index", args.neutral_index,
                  "Row (0-based, below the --ie row count) of the neutral pose in --ie; -1: "
                  "where the two arcs meet")
      ->capture_default_str()
      ->check(integer_in(-1, std::numeric_limits<int>::max()));
  add_point_input_options(cmd, args.points);
  cmd->add_flag("--json", args.json, "Machine-readable output");
  cmd->callback([&exit_code] {
    const PlaneMethod* plane = &plane_method_arg(args.plane);
    const Circle3Method* circle = &circle3_method_arg(args.circle);
    const Eigen::Matrix3Xd dp = read_points3(args.dp, csv_options(args.points));
    const Eigen::Matrix3Xd ie = read_points3(args.ie, csv_options(args.points));
    if (args.neutral_index >= ie.cols()) {
      throw std::invalid_argument("--neutral-index " + std::to_string(args.neutral_index) +
                                  " is beyond the " + std::to_string(ie.cols()) + " rows of " +
                                  args.ie);
    }
    const TwoAxisIdentification id = identify_two_axes(
        dp, ie, {.plane = plane, .circle = circle, .neutral_index = args.neutral_index});
    if (args.json) {
      const interchange::IdentificationInput input{
          std::string(plane->name), std::string(circle->name), dp, ie, length_unit(args.points)};
      std::cout << interchange::identification_to_json(id, input).dump(2) << '\n';
    } else {
      print_identification(id, plane->name, circle->name, length_unit_name(args.points));
    }
    exit_code = id.summary.ok() ? 0 : 1;
  });
}

}  // namespace arcid::cli
