#pragma once

namespace percept {
// Defined in the build's generated/percept_version.cpp (cmake/WriteVersion.cmake).
const char* version();
const char* git_hash();
}  // namespace percept
