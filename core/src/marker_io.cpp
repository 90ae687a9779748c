#include "arcid/core/marker_io.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <deque>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "arcid/core/types.hpp"
#include "text_fields.hpp"

namespace arcid {
namespace {

using detail::parse_double;
using detail::split_fields;
using detail::trim;

std::optional<long> parse_integer(std::string_view field) {
  field = trim(field);
  long value = 0;
  const auto [ptr, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (field.empty() || ec != std::errc() || ptr != field.data() + field.size()) return std::nullopt;
  return value;
}

// x, y, z from three fields: all numeric, or all empty (missing: NaN). nullopt otherwise.
std::optional<Eigen::Vector3d> parse_position(std::string_view x, std::string_view y,
                                              std::string_view z) {
  if (trim(x).empty() && trim(y).empty() && trim(z).empty()) {
    return Eigen::Vector3d::Constant(kNaN);
  }
  const auto px = parse_double(x), py = parse_double(y), pz = parse_double(z);
  if (!px || !py || !pz) return std::nullopt;
  return Eigen::Vector3d(*px, *py, *pz);
}

// Frames (ascending id) × markers (first appearance) from (frame id, marker index) → position.
MarkerTrajectories assemble(std::vector<std::string> names,
                            const std::map<std::pair<long, int>, Eigen::Vector3d>& observed,
                            std::vector<long> frame_ids, std::string units) {
  std::sort(frame_ids.begin(), frame_ids.end());
  frame_ids.erase(std::unique(frame_ids.begin(), frame_ids.end()), frame_ids.end());
  MarkerTrajectories t;
  const auto m = static_cast<Eigen::Index>(names.size());
  t.names = std::move(names);
  t.units = std::move(units);
  t.positions =
      Eigen::Matrix3Xd::Constant(3, m * static_cast<Eigen::Index>(frame_ids.size()), kNaN);
  for (std::size_t f = 0; f < frame_ids.size(); ++f) {
    for (Eigen::Index k = 0; k < m; ++k) {
      const auto it = observed.find({frame_ids[f], static_cast<int>(k)});
      if (it != observed.end()) t.positions.col(static_cast<Eigen::Index>(f) * m + k) = it->second;
    }
  }
  return t;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

MarkerTrajectories read_markers_csv(std::istream& in, const std::string& source_name) {
  std::vector<std::string> names;
  std::map<std::pair<long, int>, Eigen::Vector3d> observed;
  std::vector<long> frame_ids;
  std::string raw;
  int line_number = 0;
  bool seen_content = false;
  while (std::getline(in, raw)) {
    ++line_number;
    const std::string_view line = detail::content_of(raw);
    if (line.empty()) continue;
    const auto fields = split_fields(line);
    const auto error = [&](const std::string& what) {
      return CsvError(source_name, line_number, what);
    };
    if (fields.size() != 5) {
      throw error("expected 5 fields frame,marker,x,y,z, got " + std::to_string(fields.size()));
    }
    const auto frame = parse_integer(fields[0]);
    if (!frame) {
      if (!seen_content) {  // the header
        seen_content = true;
        continue;
      }
      throw error("frame '" + std::string(trim(fields[0])) + "' is not an integer");
    }
    seen_content = true;
    const std::string name(trim(fields[1]));
    if (name.empty()) throw error("empty marker name");
    const auto position = parse_position(fields[2], fields[3], fields[4]);
    if (!position) throw error("x, y, z must be three numbers or three empty fields");
    auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) it = names.insert(names.end(), name);
    const int marker = static_cast<int>(it - names.begin());
    if (!observed.emplace(std::make_pair(*frame, marker), *position).second) {
      throw error("marker '" + name + "' appears twice in frame " + std::to_string(*frame));
    }
    frame_ids.push_back(*frame);
  }
  if (in.bad()) throw CsvError(source_name, line_number, "read error");
  return assemble(std::move(names), observed, std::move(frame_ids), {});
}

MarkerTrajectories read_markers_trc(std::istream& in, const std::string& source_name) {
  std::string raw;
  int line_number = 0;
  // Each header line keeps its own text: the fields of one are read after the next is read.
  std::deque<std::string> header;  // stable addresses: earlier views stay valid
  const auto next_line = [&](const char* what) {
    if (!std::getline(in, raw)) {
      throw CsvError(source_name, line_number, std::string("missing ") + what);
    }
    ++line_number;
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();
    header.push_back(raw);
    return split_fields(header.back(), '\t');
  };
  const auto error = [&](const std::string& what) {
    return CsvError(source_name, line_number, what);
  };
  if (const auto f = next_line("the PathFileType line"); trim(f[0]) != "PathFileType") {
    throw error("a TRC file starts with PathFileType");
  }
  const auto keys = next_line("the header keys");
  const auto values = next_line("the header values");
  const auto value_of = [&](std::string_view key) -> std::string_view {
    for (std::size_t i = 0; i < keys.size(); ++i) {
      if (trim(keys[i]) == key) {
        if (i >= values.size()) break;
        return trim(values[i]);
      }
    }
    throw error("the header has no value for " + std::string(key));
  };
  const auto num_frames = parse_integer(value_of("NumFrames"));
  const auto num_markers = parse_integer(value_of("NumMarkers"));
  if (!num_frames || !num_markers || *num_frames < 0 || *num_markers < 0) {
    throw error("NumFrames and NumMarkers must be non-negative integers");
  }
  const std::string units(value_of("Units"));
  const auto name_fields = next_line("the marker names");
  if (name_fields.size() < 2 || trim(name_fields[0]) != "Frame#") {
    throw error("the names line starts with Frame# and Time");
  }
  std::vector<std::string> names;
  for (std::size_t i = 2; i < name_fields.size(); ++i) {
    if (!trim(name_fields[i]).empty()) names.emplace_back(trim(name_fields[i]));
  }
  if (static_cast<long>(names.size()) != *num_markers) {
    throw error("NumMarkers is " + std::to_string(*num_markers) + " but " +
                std::to_string(names.size()) + " names are given");
  }
  next_line("the X1 Y1 Z1 labels");
  std::map<std::pair<long, int>, Eigen::Vector3d> observed;
  std::vector<long> frame_ids;
  const auto m = names.size();
  while (std::getline(in, raw)) {
    ++line_number;
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();
    if (trim(raw).empty()) continue;
    auto fields = split_fields(raw, '\t');
    if (fields.size() > 2 + 3 * m) {
      throw error("expected at most " + std::to_string(2 + 3 * m) + " fields, got " +
                  std::to_string(fields.size()));
    }
    const auto frame = parse_integer(fields[0]);
    if (!frame || fields.size() < 2 || !parse_double(fields[1])) {
      throw error("a data row starts with an integer frame number and a time");
    }
    fields.resize(2 + 3 * m);  // cut-off trailing markers are missing
    for (std::size_t k = 0; k < m; ++k) {
      const auto p = parse_position(fields[2 + 3 * k], fields[3 + 3 * k], fields[4 + 3 * k]);
      if (!p) throw error("marker '" + names[k] + "': three numbers or three empty fields");
      observed[{*frame, static_cast<int>(k)}] = *p;
    }
    if (std::find(frame_ids.begin(), frame_ids.end(), *frame) != frame_ids.end()) {
      throw error("frame " + std::to_string(*frame) + " appears twice");
    }
    frame_ids.push_back(*frame);
  }
  if (in.bad()) throw CsvError(source_name, line_number, "read error");
  if (static_cast<long>(frame_ids.size()) != *num_frames) {
    throw CsvError(source_name, line_number,
                   "NumFrames is " + std::to_string(*num_frames) + " but the file has " +
                       std::to_string(frame_ids.size()) + " rows");
  }
  return assemble(std::move(names), observed, std::move(frame_ids), units);
}

MarkerTrajectories read_markers(const std::string& path) {
  if (path == "-") return read_markers_csv(std::cin, "<stdin>");
  std::ifstream in(path);
  if (!in) throw CsvError(path, 0, "cannot open file");
  const bool trc = path.size() >= 4 && lower(path.substr(path.size() - 4)) == ".trc";
  return trc ? read_markers_trc(in, path) : read_markers_csv(in, path);
}

}  // namespace arcid
