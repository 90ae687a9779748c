// Internal: figures through gnuplot. Each figure's data and script are kept beside the images
// (figures/<stem>.dat, .gp), so a figure can be re-rendered or restyled by hand.
#pragma once

#include <filesystem>
#include <string>

namespace arcid::reports {

bool gnuplot_available();

// Writes <dir>/<stem>.dat with `data` and a script that draws `body` (gnuplot commands that
// read '<stem>.dat') to <stem>.svg and <stem>.png. Returns false if gnuplot failed.
bool render_figure(const std::filesystem::path& dir, const std::string& stem,
                   const std::string& data, const std::string& body, int width = 860,
                   int height = 520);

}  // namespace arcid::reports
