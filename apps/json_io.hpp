// JSON helpers shared by the subcommands (nlohmann-json writes NaN as null).
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace arcid::cli {

template <typename Derived>
nlohmann::ordered_json to_json_array(const Eigen::MatrixBase<Derived>& v) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v(i));
  return a;
}

}  // namespace arcid::cli
