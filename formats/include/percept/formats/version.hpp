#pragma once
// The version stamps outputs carry (docs/formats.md "Version stamps"): which Percept wrote a file,
// and the format strings that a writer in one part and a reader in another must agree on.
#include <string_view>

#include "percept/core/version.hpp"

namespace percept::formats {

// "0.1.0 (git 1a2b3c4)": the `percept_version` of manifests and scene exports, and what
// `percept --version` prints after "percept " (defined in core, which `percept` links alone).
using percept::version_stamp;

// The responses export (`percept export` writes it, `percept analyze` reads it).
inline constexpr std::string_view responses_format = "percept-responses/1";

}  // namespace percept::formats
