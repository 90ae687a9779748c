#include "gnuplot.hpp"

#include <cstdlib>
#include <fstream>

namespace arcid::reports {

bool gnuplot_available() {
  static const bool available = std::system("command -v gnuplot >/dev/null 2>&1") == 0;
  return available;
}

bool render_figure(const std::filesystem::path& dir, const std::string& stem,
                   const std::string& data, const std::string& body, int width, int height) {
  std::filesystem::create_directories(dir);
  std::ofstream(dir / (stem + ".dat")) << data;
  {
    std::ofstream gp(dir / (stem + ".gp"));
    gp << "set terminal svg size " << width << "," << height << " dynamic enhanced font 'sans,12'\n"
       << "set output '" << stem << ".svg'\n"
       << body << "\n"
       << "set terminal pngcairo size " << width << "," << height << " enhanced font 'sans,10'\n"
       << "set output '" << stem << ".png'\n"
       << body << "\n";
  }
  if (!gnuplot_available()) return false;
  const std::string cmd =
      "cd '" + dir.string() + "' && gnuplot '" + stem + ".gp' >'" + stem + ".log' 2>&1";
  return std::system(cmd.c_str()) == 0;
}

}  // namespace arcid::reports
