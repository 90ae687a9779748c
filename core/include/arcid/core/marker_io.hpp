// Reading marker trajectories (core/markers.hpp) from files. Two formats:
//
// Long CSV — one row per marker and frame: `frame,marker,x,y,z`. Optional header line (first
//   content line whose frame field is not an integer), `#` comments, blank lines, spaces around
//   fields. Frames are integers, sorted ascending in the result; markers keep the order of their
//   first appearance. A missing observation is an absent row or empty x, y and z; the same
//   (frame, marker) twice is an error. Units are unknown (empty).
// TRC (motion-capture / OpenSim track row column) — tab separated: line 1 `PathFileType ...`,
//   line 2 the keys and line 3 the values of NumFrames, NumMarkers and Units, line 4
//   `Frame#  Time  name1 <tab><tab> name2 ...`, line 5 the X1 Y1 Z1 labels, then one row per
//   frame: frame number, time, then x, y, z of every marker; a marker with three empty fields (or
//   cut off at the end of the row) is missing in that frame. NumMarkers and NumFrames must match
//   the names and the rows.
//
// Any other malformed line is a CsvError naming the source and its 1-based line.
#pragma once

#include <iosfwd>
#include <string>

#include "arcid/core/csv.hpp"
#include "arcid/core/markers.hpp"

namespace arcid {

MarkerTrajectories read_markers_csv(std::istream& in, const std::string& source_name);
MarkerTrajectories read_markers_trc(std::istream& in, const std::string& source_name);

// By extension: `.trc` (any case) is TRC, anything else long CSV; "-" is CSV on standard input.
// Throws CsvError (line 0 for an unreadable file).
MarkerTrajectories read_markers(const std::string& path);

}  // namespace arcid
