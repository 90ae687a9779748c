#include <algorithm>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string_view>

#include "arcid/fitters/axis_method.hpp"
#include "arcid/fitters/registry.hpp"
#include "commands.hpp"
#include "method_args.hpp"

namespace arcid::cli {
namespace {

// Columns as wide as their longest entry plus two spaces, so none run together.
template <typename Methods>
void print_table(const char* title, const Methods& methods) {
  std::size_t name_width = 0, family_width = 0;
  for (const auto& m : methods) {
    name_width = std::max(name_width, std::string_view(m.name).size());
    family_width = std::max(family_width, to_string(m.family).size());
  }
  std::cout << title << '\n';
  for (const auto& m : methods) {
    std::cout << "  " << std::left << std::setw(static_cast<int>(name_width + 2)) << m.name
              << std::setw(static_cast<int>(family_width + 2)) << to_string(m.family) << "min "
              << m.min_points << "  " << m.reference << '\n';
  }
}

}  // namespace

void add_list_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("list", "List every registered method");
  static bool json = false;
  cmd->add_flag("--json", json, "Machine-readable output");
  cmd->callback([&exit_code] {
    if (json) {
      nlohmann::ordered_json out;
      out["circle2"] = nlohmann::ordered_json::array();
      for (const auto& m : circle2_methods()) {
        out["circle2"].push_back({{"name", m.name},
                                  {"family", to_string(m.family)},
                                  {"min_points", m.min_points},
                                  {"reference", m.reference},
                                  {"options", option_fields_json(fit_with_options(m, {}).fields)}});
      }
      out["plane"] = nlohmann::ordered_json::array();
      for (const auto& m : plane_methods()) {
        out["plane"].push_back({{"name", m.name},
                                {"family", to_string(m.family)},
                                {"min_points", m.min_points},
                                {"reference", m.reference},
                                {"options", option_fields_json(fit_with_options(m, {}).fields)}});
      }
      out["circle3"] = nlohmann::ordered_json::array();
      for (const auto& m : circle3_methods()) {
        out["circle3"].push_back({{"name", m.name},
                                  {"family", to_string(m.family)},
                                  {"min_points", m.min_points},
                                  {"reference", m.reference},
                                  {"options", option_fields_json(fit_with_options(m, {}).fields)}});
      }
      out["axis"] = nlohmann::ordered_json::array();
      for (const auto& m : axis_methods()) {
        out["axis"].push_back({{"name", m.name},
                               {"family", to_string(m.family)},
                               {"min_markers", m.min_markers},
                               {"pose_based", m.pose_based},
                               {"axes", m.axes},
                               {"reference", m.reference},
                               {"options", option_fields_json(fit_with_options(m, {}).fields)}});
      }
      std::cout << out.dump(2) << '\n';
    } else {
      print_table("2D circle fitters (arcid fit2d --method NAME):", circle2_methods());
      print_table("\n3D plane fitters (arcid fit3d --plane NAME):", plane_methods());
      print_table("\n3D circle fitters (arcid fit3d --circle NAME; each after a plane fit):",
                  circle3_methods());
      std::size_t axis_width = 0;
      for (const auto& m : axis_methods()) {
        axis_width = std::max(axis_width, std::string_view(m.name).size());
      }
      std::cout << "\nJoint-axis methods (arcid axis --method NAME; markers, pose-based):\n";
      for (const auto& m : axis_methods()) {
        std::cout << "  " << std::left << std::setw(static_cast<int>(axis_width + 2)) << m.name
                  << std::setw(11) << to_string(m.family) << "min " << m.min_markers
                  << (m.pose_based ? " pose" : "     ") << "  " << m.reference << '\n';
      }
    }
    exit_code = 0;
  });
}

}  // namespace arcid::cli
