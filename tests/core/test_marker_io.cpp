// Marker trajectory readers: long CSV and TRC, missing observations, and line-numbered errors.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "arcid/core/marker_io.hpp"

namespace arcid {
namespace {

MarkerTrajectories csv(const std::string& text) {
  std::istringstream in(text);
  return read_markers_csv(in, "m.csv");
}
MarkerTrajectories trc(const std::string& text) {
  std::istringstream in(text);
  return read_markers_trc(in, "m.trc");
}

int error_line(const auto& read, const std::string& text) {
  try {
    read(text);
  } catch (const CsvError& e) {
    return e.line();
  }
  return -1;
}

TEST(MarkerCsv, LongFormWithHeaderCommentsAndMissingRows) {
  const MarkerTrajectories t =
      csv("# trial 1\n"
          "frame,marker,x,y,z\n"
          "2, heel, 1, 2, 3\n"
          "1,toe,4,5,6   # first frame\n"
          "\n"
          "1,heel,7,8,9\n"
          "2,toe,,,\n");
  ASSERT_EQ(t.markers(), 2);
  ASSERT_EQ(t.frames(), 2);
  EXPECT_EQ(t.names[0], "heel");                    // first appearance
  EXPECT_EQ(t.at(0, 0), Eigen::Vector3d(7, 8, 9));  // frame 1 sorts first
  EXPECT_EQ(t.at(0, 1), Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(t.at(1, 0), Eigen::Vector3d(1, 2, 3));
  EXPECT_TRUE(t.missing(1, 1));
  EXPECT_TRUE(t.units.empty());
}

TEST(MarkerCsv, AbsentRowIsMissing) {
  const MarkerTrajectories t = csv("0,a,1,2,3\n0,b,1,2,4\n1,a,1,2,5\n");
  EXPECT_TRUE(t.missing(1, 1));
  EXPECT_FALSE(t.missing(1, 0));
}

TEST(MarkerCsv, MalformedLinesNameTheLine) {
  const auto read = [](const std::string& s) { return csv(s); };
  EXPECT_EQ(error_line(read, "frame,marker,x,y,z\n0,a,1,2,3\n0,b,1,2\n"), 3);
  EXPECT_EQ(error_line(read, "0,a,1,2,3\nx,a,1,2,3\n"), 2);
  EXPECT_EQ(error_line(read, "0,a,1,2,3\n0,a,1,2,4\n"), 2);  // duplicate
  EXPECT_EQ(error_line(read, "0,a,1,,3\n"), 1);              // partly empty
  EXPECT_EQ(error_line(read, "0,,1,2,3\n"), 1);              // no name
  EXPECT_EQ(error_line(read, "0,a,1,2,abc\n"), 1);
}

constexpr const char* kTrc =
    "PathFileType\t4\t(X/Y/Z)\tm.trc\n"
    "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumF"
    "rames\n"
    "100\t100\t3\t2\tmm\t100\t1\t3\n"
    "Frame#\tTime\tHeel\t\t\tToe\t\t\n"
    "\t\tX1\tY1\tZ1\tX2\tY2\tZ2\n"
    "\n"
    "1\t0.00\t1\t2\t3\t4\t5\t6\n"
    "2\t0.01\t7\t8\t9\t\t\t\n"
    "3\t0.02\t10\t11\t12\n";

TEST(MarkerTrc, HeaderNamesUnitsAndMissingMarkers) {
  const MarkerTrajectories t = trc(kTrc);
  ASSERT_EQ(t.markers(), 2);
  ASSERT_EQ(t.frames(), 3);
  EXPECT_EQ(t.names[1], "Toe");
  EXPECT_EQ(t.units, "mm");
  EXPECT_EQ(t.at(0, 1), Eigen::Vector3d(4, 5, 6));
  EXPECT_TRUE(t.missing(1, 1));
  EXPECT_TRUE(t.missing(2, 1));  // cut off at the end of the row
  EXPECT_EQ(t.at(2, 0), Eigen::Vector3d(10, 11, 12));
}

TEST(MarkerTrc, MalformedFilesNameTheLine) {
  const auto read = [](const std::string& s) { return trc(s); };
  std::string bad = kTrc;
  bad.replace(bad.find("7\t8\t9"), 5, "7\tx\t9");
  EXPECT_EQ(error_line(read, bad), 8);
  std::string count = kTrc;
  count.replace(count.find("100\t100\t3\t2"), 11, "100\t100\t3\t3");
  EXPECT_EQ(error_line(read, count), 4);  // NumMarkers vs names
  std::string frames = kTrc;
  frames.replace(frames.find("100\t100\t3"), 9, "100\t100\t5");
  EXPECT_GE(error_line(read, frames), 9);  // NumFrames vs rows, at the end
  EXPECT_EQ(error_line(read, "hello\n"), 1);
}

}  // namespace
}  // namespace arcid
