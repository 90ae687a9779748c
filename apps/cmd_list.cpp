#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "arcid/fitters/axis_method.hpp"
#include "arcid/fitters/registry.hpp"
#include "commands.hpp"

namespace arcid::cli {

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
                                  {"reference", m.reference}});
      }
      out["plane"] = nlohmann::ordered_json::array();
      for (const auto& m : plane_methods()) {
        out["plane"].push_back({{"name", m.name},
                                {"family", to_string(m.family)},
                                {"min_points", m.min_points},
                                {"reference", m.reference}});
      }
      out["circle3"] = nlohmann::ordered_json::array();
      for (const auto& m : circle3_methods()) {
        out["circle3"].push_back({{"name", m.name},
                                  {"family", to_string(m.family)},
                                  {"min_points", m.min_points},
                                  {"reference", m.reference}});
      }
      out["axis"] = nlohmann::ordered_json::array();
      for (const auto& m : axis_methods()) {
        out["axis"].push_back({{"name", m.name},
                               {"family", to_string(m.family)},
                               {"min_markers", m.min_markers},
                               {"pose_based", m.pose_based},
                               {"axes", m.axes},
                               {"reference", m.reference}});
      }
      std::cout << out.dump(2) << '\n';
    } else {
      std::cout << "2D circle fitters (arcid fit2d --method NAME):\n";
      for (const auto& m : circle2_methods()) {
        std::cout << "  " << std::left << std::setw(14) << m.name << std::setw(11)
                  << to_string(m.family) << "min " << m.min_points << "  " << m.reference << '\n';
      }
      std::cout << "\n3D plane fitters (arcid fit3d --plane NAME):\n";
      for (const auto& m : plane_methods()) {
        std::cout << "  " << std::left << std::setw(14) << m.name << std::setw(11)
                  << to_string(m.family) << "min " << m.min_points << "  " << m.reference << '\n';
      }
      std::cout << "\n3D circle fitters (arcid fit3d --circle NAME; each after a plane fit):\n";
      for (const auto& m : circle3_methods()) {
        std::cout << "  " << std::left << std::setw(26) << m.name << std::setw(11)
                  << to_string(m.family) << "min " << m.min_points << "  " << m.reference << '\n';
      }
      std::cout << "\nJoint-axis methods (arcid axis --method NAME; markers, pose-based):\n";
      for (const auto& m : axis_methods()) {
        std::cout << "  " << std::left << std::setw(34) << m.name << std::setw(11)
                  << to_string(m.family) << "min " << m.min_markers
                  << (m.pose_based ? " pose" : "     ") << "  " << m.reference << '\n';
      }
    }
    exit_code = 0;
  });
}

}  // namespace arcid::cli
