// Reading a JSON file given on the command line: the document, or std::invalid_argument (exit
// 2) saying why it cannot be opened or where it is not JSON.
#pragma once

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "arcid/core/file_io.hpp"

namespace arcid::cli {

inline nlohmann::ordered_json read_json_file(const std::string& path) {
  if (const std::string why = open_failure_reason(path); !why.empty()) {
    throw std::invalid_argument("cannot open " + path + " (" + why + ")");
  }
  std::ifstream in(path);
  try {
    return nlohmann::ordered_json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::invalid_argument(path + ": not valid JSON (" + e.what() + ")");
  }
}

}  // namespace arcid::cli
