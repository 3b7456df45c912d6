#include "percept/formats/version.hpp"

#include "percept/core/version.hpp"

namespace percept::formats {

std::string version_stamp() { return std::string(version()) + " (git " + git_hash() + ")"; }

}  // namespace percept::formats
