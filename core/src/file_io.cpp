#include "arcid/core/file_io.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace arcid {

void write_file_atomic(const std::filesystem::path& path, std::string_view contents) {
  namespace fs = std::filesystem;
  if (fs::is_directory(path)) {
    throw std::runtime_error("cannot write " + path.string() + ": is a directory");
  }
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  // The process id keeps concurrent writers (MPI ranks, parallel tests) off each other's file.
  const fs::path tmp = path.string() + ".tmp-" + std::to_string(static_cast<long long>(::getpid()));
  const auto fail = [&tmp](const std::string& what) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw std::runtime_error(what);
  };
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) fail("cannot write " + tmp.string() + ": " + std::strerror(errno));
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.flush();
    if (!out) fail("write failed: " + tmp.string());
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) fail("cannot write " + path.string() + ": " + ec.message());
}

std::string open_failure_reason(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status s = fs::status(path, ec);
  if (path.empty()) return "empty file name";
  if (!fs::exists(s)) return "no such file";
  if (fs::is_directory(s)) return "is a directory";
  std::ifstream probe(path);
  if (probe) return {};
  return std::strerror(errno);
}

}  // namespace arcid
