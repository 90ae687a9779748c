#include <gtest/gtest.h>

#include <sstream>

#include "arcid/core/csv.hpp"

namespace arcid {
namespace {

Eigen::MatrixXd parse(const std::string& text, int dims) {
  std::istringstream in(text);
  return read_points_csv(in, dims, "test.csv");
}

int error_line(const std::string& text, int dims) {
  try {
    parse(text, dims);
  } catch (const CsvError& e) {
    return e.line();
  }
  return -1;
}

TEST(Csv, ReadsHeaderCommentsBlankLinesAndCrLf) {
  const auto m = parse("x,y\r\n# a comment\n\n1.5, -2\n  3e2 ,4 # trailing\n+5,6\n", 2);
  ASSERT_EQ(m.cols(), 3);
  EXPECT_EQ(m(0, 0), 1.5);
  EXPECT_EQ(m(1, 0), -2.0);
  EXPECT_EQ(m(0, 1), 300.0);
  EXPECT_EQ(m(0, 2), 5.0);
}

TEST(Csv, ReadsThreeColumns) {
  const auto m = parse("1,2,3\n4,5,6\n", 3);
  ASSERT_EQ(m.rows(), 3);
  ASSERT_EQ(m.cols(), 2);
  EXPECT_EQ(m(2, 1), 6.0);
}

TEST(Csv, NamesTheLineOfAMalformedRow) {
  EXPECT_EQ(error_line("x,y\n1,2\n3,abc\n", 2), 3);
  EXPECT_EQ(error_line("1,2\n3,4,5\n", 2), 2);
  EXPECT_EQ(error_line("1,2\n\n3\n", 2), 3);
  EXPECT_EQ(error_line("1,2\nx,y\n", 2), 2);  // a header is only allowed first
  EXPECT_EQ(error_line("1,,2\n", 2), 1);
  EXPECT_EQ(error_line("1,2,\n", 2), 1);
  EXPECT_EQ(error_line("1,+-2\n", 2), 1);  // one sign only
  EXPECT_EQ(error_line("1,+\n", 2), 1);
}

TEST(Csv, MessageNamesSourceAndLine) {
  try {
    parse("1,2\n1;2\n", 2);
    FAIL() << "no error";
  } catch (const CsvError& e) {
    EXPECT_NE(std::string(e.what()).find("test.csv:2:"), std::string::npos) << e.what();
  }
}

std::string error_text(const std::string& text, int dims, const PointCsvOptions& options = {}) {
  std::istringstream in(text);
  try {
    read_points_csv(in, dims, "test.csv", options);
  } catch (const CsvError& e) {
    return e.what();
  }
  return "";
}

TEST(Csv, EmptyOrHeaderOnlyInputIsAnErrorWithoutALineNumber) {
  EXPECT_EQ(error_text("# nothing\n\n", 2), "test.csv: no data rows");
  EXPECT_EQ(error_text("x,y\n", 2), "test.csv: no data rows (a header only)");
  EXPECT_EQ(error_text("", 3), "test.csv: no data rows");
}

TEST(Csv, DetectsTabSemicolonAndSpaceDelimiters) {
  for (const char* text :
       {"x\ty\tz\n1\t2\t3\n4\t5\t6\n", "x;y;z\n1;2;3\n4;5;6\n", "x  y z\n1 2   3\n 4\t5 6\n"}) {
    const auto m = parse(text, 3);
    ASSERT_EQ(m.cols(), 2) << text;
    EXPECT_EQ(m(2, 0), 3.0) << text;
    EXPECT_EQ(m(0, 1), 4.0) << text;
  }
  EXPECT_EQ(error_line("1;2\n3,4\n", 2), 2);  // one delimiter per file
}

TEST(Csv, SelectsColumnsByNameOrNumber) {
  const std::string text = "frame,time,mx,my,mz\nf001,0.0,1,2,3\nf002,0.1,4,5,6\n";
  std::istringstream by_name(text);
  const auto a = read_points_csv(by_name, 3, "t", {.columns = {"mx", "my", "mz"}});
  ASSERT_EQ(a.cols(), 2);
  EXPECT_EQ(a(0, 0), 1.0);
  EXPECT_EQ(a(2, 1), 6.0);
  std::istringstream by_number(text);
  const auto b = read_points_csv(by_number, 2, "t", {.columns = {"5", "3"}});
  EXPECT_EQ(b(0, 0), 3.0);
  EXPECT_EQ(b(1, 1), 4.0);
  EXPECT_NE(error_text(text, 3, {.columns = {"mx", "my", "q"}}).find("no column 'q'"),
            std::string::npos);
  EXPECT_NE(error_text("1,2\n", 2, {.columns = {"x", "y"}}).find("no header"), std::string::npos);
  EXPECT_NE(error_text(text, 3, {.columns = {"mx", "my"}}).find("2 columns chosen for 3D"),
            std::string::npos);
  EXPECT_EQ(error_line("a,b\n1,2\n3\n", 2), 3);
  std::istringstream short_row("a,b,c\n1,2,3\n4,5\n");
  EXPECT_THROW(read_points_csv(short_row, 2, "t", {.columns = {"a", "c"}}), CsvError);
}

TEST(Csv, NonFiniteValuesParseAndAreLeftToTheFitter) {
  const auto m = parse("nan,1\ninf,2\n", 2);
  EXPECT_TRUE(std::isnan(m(0, 0)));
  EXPECT_TRUE(std::isinf(m(0, 1)));
}

TEST(Csv, UnreadableFileSaysWhy) {
  const auto message = [](const std::string& path) {
    try {
      read_points2(path);
    } catch (const CsvError& e) {
      EXPECT_EQ(e.line(), 0);
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(message("/nonexistent/points.csv"),
            "/nonexistent/points.csv: cannot open (no such file)");
  EXPECT_EQ(message("/"), "/: cannot open (is a directory)");
}

}  // namespace
}  // namespace arcid
