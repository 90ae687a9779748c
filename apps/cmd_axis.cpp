// arcid axis: one joint axis (or two) from marker trajectories with a joint-axis method.
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "arcid/core/marker_io.hpp"
#include "arcid/fitters/axis_method.hpp"
#include "arcid/interchange/json_codec.hpp"
#include "commands.hpp"
#include "method_args.hpp"

namespace arcid::cli {
namespace {

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) out.push_back(item);
  return out;
}

Eigen::Vector3d parse_point(const std::string& text) {
  const auto fields = split_list(text);
  Eigen::Vector3d p;
  bool ok = fields.size() == 3;
  for (std::size_t i = 0; ok && i < 3; ++i) {
    try {
      std::size_t used = 0;
      p[static_cast<Eigen::Index>(i)] = std::stod(fields[i], &used);
      ok = used == fields[i].size();
    } catch (const std::exception&) {
      ok = false;
    }
  }
  if (!ok) throw std::invalid_argument("--reference expects x,y,z, got '" + text + "'");
  return p;
}

nlohmann::ordered_json axis_json(const Axis3& axis) { return interchange::axis_to_json(axis); }

std::string vector_text(const Eigen::Vector3d& x) {
  std::ostringstream os;
  os.precision(12);
  os << x.x() << ", " << x.y() << ", " << x.z();
  return os.str();
}

}  // namespace

void add_axis_command(CLI::App& app, int& exit_code) {
  struct Args {
    std::string method;
    std::string distal;
    std::string proximal;
    std::string markers;
    std::string reference;
    std::vector<std::string> options;
    bool json = false;
  };
  static Args args;
  auto* cmd = app.add_subcommand(
      "axis",
      "Identify a joint axis from marker trajectories (long CSV frame,marker,x,y,z or TRC)");
  cmd->add_option("--method", args.method, "Joint-axis method (see `arcid list`)")->required();
  cmd->add_option("--distal", args.distal, "Distal segment's markers (.csv or .trc; - for stdin)")
      ->required();
  cmd->add_option("--proximal", args.proximal,
                  "Proximal segment's markers (≥ 3); without it the lab is the proximal frame");
  cmd->add_option("--markers", args.markers,
                  "Distal markers to use, comma separated (arc methods: the first)");
  cmd->add_option("--reference", args.reference,
                  "x,y,z: the axis point is the one nearest to it (default: distal centroid)");
  add_named_options(cmd, "--option", args.options, "method (mfha's min_angle in radians)");
  cmd->add_flag("--json", args.json, "Machine-readable output");
  cmd->callback([&exit_code] {
    const AxisMethod* method = find_axis_method(args.method);
    if (method == nullptr) {
      throw std::invalid_argument("unknown axis method '" + args.method + "' (see `arcid list`)");
    }
    const ConfiguredFit<AxisFitFn> configured =
        fit_with_option_args(*method, args.options, "--option");
    MarkerTrajectories distal = read_markers(args.distal);
    if (!args.markers.empty()) distal = select_markers(distal, split_list(args.markers));
    std::optional<MarkerTrajectories> proximal;
    if (!args.proximal.empty()) {
      proximal = read_markers(args.proximal);
      if (proximal->frames() != distal.frames()) {
        throw std::invalid_argument(args.distal + " has " + std::to_string(distal.frames()) +
                                    " frames but " + args.proximal + " has " +
                                    std::to_string(proximal->frames()));
      }
    }
    AxisInput input{.distal = &distal, .proximal = proximal ? &*proximal : nullptr};
    if (!args.reference.empty()) input.reference = parse_point(args.reference);
    const AxisFit fit = configured.fit(input);
    const std::string units = distal.units.empty() ? "input" : distal.units;
    if (args.json) {
      nlohmann::ordered_json out = {{"method", method->name},
                                    {"status", to_string(fit.summary.status)},
                                    {"message", fit.summary.message},
                                    {"iterations", fit.summary.iterations}};
      if (method->axes == 2) {
        const Axis3 second = fit.second ? fit.second->axis : Axis3{};
        const DhParameters dh = fit.second ? fit.second->dh : DhParameters{kNaN, kNaN, kNaN, kNaN};
        out["axes"] = {{"first", axis_json(fit.axis)}, {"second", axis_json(second)}};
        out["dh"] = {{"theta", dh.theta}, {"d", dh.d}, {"a", dh.a}, {"alpha", dh.alpha}};
        out["rms_residual"] = fit.rms_residual;
      } else {
        out["axis"] = axis_json(fit.axis);
      }
      nlohmann::ordered_json diagnostics = nlohmann::ordered_json::object();
      for (const auto& d : fit.diagnostics) diagnostics[d.name] = d.value;
      out["diagnostics"] = diagnostics;
      out["units"] = {{"length", units}, {"angle", "rad"}};
      out["options"] = options_json(configured.fields);
      std::cout << out.dump(2) << '\n';
    } else {
      std::cout.precision(12);
      std::cout << "method           " << method->name << "\nstatus           "
                << to_string(fit.summary.status) << " (" << fit.summary.message << ")\n";
      const auto print_axis = [](const char* label, const Axis3& a) {
        std::cout << label << " point      " << vector_text(a.point) << '\n'
                  << label << " direction  " << vector_text(a.direction) << '\n';
      };
      print_axis("axis ", fit.axis);
      if (fit.second) {
        print_axis("axis2", fit.second->axis);
        const DhParameters& dh = fit.second->dh;
        std::cout << "dh (theta d a alpha)  " << dh.theta << ' ' << dh.d << ' ' << dh.a << ' '
                  << dh.alpha << "\nrms residual     " << fit.rms_residual << '\n';
      }
      for (const auto& d : fit.diagnostics) std::cout << d.name << "  " << d.value << '\n';
      std::cout << "units            length " << units << ", angles rad\n";
    }
    exit_code = fit.summary.ok() ? 0 : 1;
  });
}

}  // namespace arcid::cli
