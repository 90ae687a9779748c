// File-system helpers shared by every module that writes or reads files: the atomic writer (a
// killed run never leaves a half-written file under its final name) and the reason a file
// cannot be opened, for error messages that say why.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace arcid {

// Writes `contents` to `path` atomically: to a temporary file in the same directory (created
// if missing), then renamed over `path`. Throws std::runtime_error naming `path` when it is a
// directory or cannot be written; the temporary file is removed on every failure.
void write_file_atomic(const std::filesystem::path& path, std::string_view contents);

// Empty when `path` is a file that can be opened for reading; otherwise why not: "no such
// file", "is a directory" (which std::ifstream opens without complaint, then fails to read),
// "Permission denied", ... (the system's message), for "cannot open PATH (REASON)".
std::string open_failure_reason(const std::filesystem::path& path);

}  // namespace arcid
