find_package(nlohmann_json 3 REQUIRED)
# One file per section, src/section_<stem>.cpp, registered in ARCID_REPORT_SECTIONS (sections.hpp).
file(GLOB ARCID_SECTION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/section_*.cpp)
arcid_add_module(reports
  SOURCES src/report.cpp src/table.cpp src/document.cpp src/gnuplot.cpp src/rank_correlation.cpp
          src/findings.cpp ${ARCID_SECTION_SOURCES}
  PUBLIC_DEPS arcid::core
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
