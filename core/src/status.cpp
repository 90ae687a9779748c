#include "arcid/core/status.hpp"

#include <array>
#include <utility>

namespace arcid {
namespace {
constexpr std::array<std::pair<FitStatus, std::string_view>, 8> kNames{{
    {FitStatus::ok, "ok"},
    {FitStatus::max_iterations, "max_iterations"},
    {FitStatus::too_few_points, "too_few_points"},
    {FitStatus::non_finite_input, "non_finite_input"},
    {FitStatus::degenerate_input, "degenerate_input"},
    {FitStatus::numerical_failure, "numerical_failure"},
    {FitStatus::invalid_options, "invalid_options"},
    {FitStatus::not_run, "not_run"},
}};
}  // namespace

std::string_view to_string(FitStatus status) {
  for (const auto& [s, name] : kNames) {
    if (s == status) return name;
  }
  return "unknown";
}

std::optional<FitStatus> fit_status_from_string(std::string_view text) {
  for (const auto& [s, name] : kNames) {
    if (name == text) return s;
  }
  return std::nullopt;
}

}  // namespace arcid
