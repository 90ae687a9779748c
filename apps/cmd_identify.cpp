#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

#include "arcid/core/csv.hpp"
#include "arcid/core/residuals.hpp"
#include "arcid/core/units.hpp"
#include "arcid/fitters/registry.hpp"
#include "arcid/fitters/two_axis_identification.hpp"
#include "commands.hpp"
#include "fit3d_json.hpp"
#include "json_io.hpp"
#include "method_args.hpp"

namespace arcid::cli {
namespace {

std::string_view kind_name(LinePairKind kind) {
  switch (kind) {
    case LinePairKind::skew:
      return "skew";
    case LinePairKind::intersecting:
      return "intersecting";
    case LinePairKind::parallel:
      return "parallel";
    case LinePairKind::coincident:
      return "coincident";
  }
  return "unknown";
}

nlohmann::ordered_json dh_json(const char* joint, const DhParameters& p, const DhParameters& sd) {
  return {{"joint", joint},
          {"theta_deg", p.theta * kDegreesPerRadian},
          {"d", p.d},
          {"a", p.a},
          {"alpha_deg", p.alpha * kDegreesPerRadian},
          {"sd",
           {{"theta_deg", sd.theta * kDegreesPerRadian},
            {"d", sd.d},
            {"a", sd.a},
            {"alpha_deg", sd.alpha * kDegreesPerRadian}}}};
}

nlohmann::ordered_json fit_json(const AxisEstimate& e, Points3 points) {
  const bool written = e.fit.summary.output_written;
  return {{"status", to_string(e.fit.summary.status)},
          {"message", e.fit.summary.message},
          {"points", points.cols()},
          {"center", to_json_array(e.fit.circle.center)},
          {"normal", to_json_array(e.fit.circle.normal)},
          {"radius", e.fit.circle.radius},
          {"iterations", e.fit.summary.iterations},
          {"rms_residual", written ? rms(circle3_distances(points, e.fit.circle)) : kNaN},
          {"noise_sigma", e.noise_sigma},
          {"direction_sd_deg", e.direction_sd * kDegreesPerRadian},
          {"point_sd", e.point_sd}};
}

}  // namespace

void add_identify_command(CLI::App& app, int& exit_code) {
  struct Args {
    std::string dp;
    std::string ie;
    std::string plane = "svd";
    std::string circle = "geometric3d";
    int neutral_index = -1;
    bool json = false;
  };
  static Args args;
  auto* cmd = app.add_subcommand(
      "identify",
      "Identify the two ankle axes (UAJ, STJ) and their D-H chain from two arcs of one marker");
  cmd->add_option("--dp", args.dp, "CSV x,y,z: dorsi/plantarflexion arc (STJ fixed)")->required();
  cmd->add_option("--ie", args.ie, "CSV x,y,z: inversion/eversion arc (UAJ fixed)")->required();
  cmd->add_option("--plane", args.plane, "Plane method (see `arcid list`)")->capture_default_str();
  cmd->add_option("--circle", args.circle, "3D circle method (see `arcid list`)")
      ->capture_default_str();
  cmd->add_option("--neutral-index", args.neutral_index,
                  "Row (0-based) of the neutral pose in --ie; -1: where the two arcs meet")
      ->capture_default_str();
  cmd->add_flag("--json", args.json, "Machine-readable output");
  cmd->callback([&exit_code] {
    const PlaneMethod* plane = &plane_method_arg(args.plane);
    const Circle3Method* circle = &circle3_method_arg(args.circle);
    const Eigen::Matrix3Xd dp = read_points3(args.dp);
    const Eigen::Matrix3Xd ie = read_points3(args.ie);
    if (args.neutral_index >= ie.cols()) {
      throw std::invalid_argument("--neutral-index " + std::to_string(args.neutral_index) +
                                  " is beyond the " + std::to_string(ie.cols()) + " rows of " +
                                  args.ie);
    }
    const TwoAxisIdentification id = identify_two_axes(
        dp, ie, {.plane = plane, .circle = circle, .neutral_index = args.neutral_index});
    const auto axis_json = [](const Axis3& a) {
      return nlohmann::ordered_json{{"point", to_json_array(a.point)},
                                    {"direction", to_json_array(a.direction)}};
    };
    if (args.json) {
      const nlohmann::ordered_json out = {
          {"status", to_string(id.summary.status)},
          {"message", id.summary.message},
          {"plane_method", plane->name},
          {"circle_method", circle->name},
          // Not "units" (nor "frame"): `arcid robot tune --axes` reads "units" as "mm" or "m",
          // and the CSV files do not say which; lengths are in the files' unit, angles in deg.
          {"length_unit", "input"},
          {"angle_unit", "deg"},
          {"reference_frame", "input (digitizer)"},  // "frame" is robot tune's transform block
          {"axes", {{"uaj", axis_json(id.uaj.axis)}, {"stj", axis_json(id.stj.axis)}}},
          {"fits", {{"uaj", fit_json(id.uaj, dp)}, {"stj", fit_json(id.stj, ie)}}},
          {"angle_deg", id.angle * kDegreesPerRadian},
          {"angle_sd_deg", id.angle_sd * kDegreesPerRadian},
          {"distance", id.distance},
          {"distance_sd", id.distance_sd},
          {"common_normal",
           {{"kind", kind_name(id.common_normal.kind)},
            {"foot_uaj", to_json_array(id.common_normal.foot_first)},
            {"foot_stj", to_json_array(id.common_normal.foot_second)}}},
          {"neutral_marker", to_json_array(id.neutral_marker)},
          {"dh",
           {{"convention", "standard: A = Rz(theta) Tz(d) Tx(a) Rx(alpha)"},
            {"base",
             {{"origin", to_json_array(id.base.origin)},
              {"x", to_json_array(id.base.x)},
              {"z", to_json_array(id.base.z)}}},
            {"rows",
             {dh_json("uaj", id.dh[0], id.dh_sd[0]), dh_json("stj", id.dh[1], id.dh_sd[1])}}}},
          {"uncertainty",
           "1-sigma, linearised: Gauss-Newton covariance of each circle propagated by central "
           "differences"},
          {"observability",
           {{"uaj", observability_json(id.uaj.observability, kCircle3JacobianName)},
            {"stj", observability_json(id.stj.observability, kCircle3JacobianName)}}}};
      std::cout << out.dump(2) << '\n';
    } else {
      const auto v = [](const Eigen::Vector3d& x) {
        std::ostringstream os;
        os.precision(8);
        os << "(" << x.x() << ", " << x.y() << ", " << x.z() << ")";
        return os.str();
      };
      std::cout.precision(8);
      std::cout << "status    " << to_string(id.summary.status) << " (" << id.summary.message
                << ")\nmethods   plane " << plane->name << ", circle " << circle->name
                << "\nUAJ       point " << v(id.uaj.axis.point) << " direction "
                << v(id.uaj.axis.direction) << " (±" << id.uaj.direction_sd * kDegreesPerRadian
                << "°)\nSTJ       point " << v(id.stj.axis.point) << " direction "
                << v(id.stj.axis.direction) << " (±" << id.stj.direction_sd * kDegreesPerRadian
                << "°)\nangle     " << id.angle * kDegreesPerRadian << "° ± "
                << id.angle_sd * kDegreesPerRadian << "°\ndistance  " << id.distance << " ± "
                << id.distance_sd << " (" << kind_name(id.common_normal.kind) << ")\n";
      const char* names[] = {"UAJ->STJ", "STJ->mark"};
      for (int r = 0; r < 2; ++r) {
        const DhParameters& p = id.dh[r];
        const DhParameters& s = id.dh_sd[r];
        std::cout << "D-H " << names[r] << "  theta " << p.theta * kDegreesPerRadian << "° ± "
                  << s.theta * kDegreesPerRadian << "°, d " << p.d << " ± " << s.d << ", a " << p.a
                  << " ± " << s.a << ", alpha " << p.alpha * kDegreesPerRadian << "° ± "
                  << s.alpha * kDegreesPerRadian << "°\n";
      }
      std::cout << "O4        UAJ " << id.uaj.observability.o4 << ", STJ "
                << id.stj.observability.o4 << '\n';
    }
    exit_code = id.summary.ok() ? 0 : 1;
  });
}

}  // namespace arcid::cli
