// Build provenance recorded in every experiment manifest.
#pragma once

#include <string_view>

namespace arcid::exp {

std::string_view version();       // the project version (CMake project())
std::string_view git_revision();  // `git describe --always --dirty` at configure time
std::string_view build_type();    // CMAKE_BUILD_TYPE

}  // namespace arcid::exp
