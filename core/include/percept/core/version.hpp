#pragma once
#include <string>

namespace percept {
// Defined in the build's generated/percept_version.cpp (cmake/WriteVersion.cmake).
const char* version();
const char* git_hash();

// "0.1.0 (git 1a2b3c4)": what `percept --version` prints after "percept ", and the
// `percept_version` of the outputs (formats/version.hpp names it there, docs/formats.md "Version
// stamps"). Here, in core, because `percept` itself links core only.
inline std::string version_stamp() { return std::string(version()) + " (git " + git_hash() + ")"; }
}  // namespace percept
