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

TEST(Csv, EmptyInputGivesNoPoints) { EXPECT_EQ(parse("# nothing\n\n", 2).cols(), 0); }

TEST(Csv, NonFiniteValuesParseAndAreLeftToTheFitter) {
  const auto m = parse("nan,1\ninf,2\n", 2);
  EXPECT_TRUE(std::isnan(m(0, 0)));
  EXPECT_TRUE(std::isinf(m(0, 1)));
}

TEST(Csv, MissingFileIsAnError) { EXPECT_THROW(read_points2("/nonexistent/points.csv"), CsvError); }

}  // namespace
}  // namespace arcid
