// The atomic writer and the reasons a file cannot be opened; the length units.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "arcid/core/file_io.hpp"
#include "arcid/core/length_unit.hpp"

namespace arcid {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("arcid_file_io_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string contents(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(WriteFileAtomic, WritesCreatingParentsAndReplaces) {
  const fs::path dir = scratch("write");
  const fs::path target = dir / "a" / "b.txt";
  write_file_atomic(target, "first");
  write_file_atomic(target, "second");
  EXPECT_EQ(contents(target), "second");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir / "a"), fs::directory_iterator{}), 1);
  fs::remove_all(dir);
}

TEST(WriteFileAtomic, ADirectoryTargetFailsAndLeavesNoTemporaryFile) {
  const fs::path dir = scratch("dir");
  fs::create_directory(dir / "out.csv");
  try {
    write_file_atomic(dir / "out.csv", "x");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1);
  fs::remove_all(dir);
}

TEST(OpenFailureReason, SaysWhy) {
  const fs::path dir = scratch("reason");
  EXPECT_EQ(open_failure_reason(dir / "missing.csv"), "no such file");
  EXPECT_EQ(open_failure_reason(dir), "is a directory");
  EXPECT_EQ(open_failure_reason(""), "empty file name");
  std::ofstream(dir / "readable.csv") << "1,2\n";
  EXPECT_EQ(open_failure_reason(dir / "readable.csv"), "");
  const fs::path locked = dir / "locked.csv";
  std::ofstream(locked) << "1,2\n";
  fs::permissions(locked, fs::perms::none);
  // root reads anything: the check applies only to an ordinary user.
  if (!std::ifstream(locked)) {
    EXPECT_EQ(open_failure_reason(locked), "Permission denied");
  }
  fs::remove_all(dir);
}

TEST(LengthUnit, NamesRoundTripAndScale) {
  for (const LengthUnit u : {LengthUnit::mm, LengthUnit::m, LengthUnit::in}) {
    EXPECT_EQ(length_unit_from_string(to_string(u)), u);
  }
  EXPECT_FALSE(length_unit_from_string("cm").has_value());
  EXPECT_EQ(metres_per(LengthUnit::mm), 1e-3);
  EXPECT_EQ(metres_per(LengthUnit::in), 0.0254);
}

}  // namespace
}  // namespace arcid
