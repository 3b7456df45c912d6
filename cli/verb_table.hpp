#pragma once
// The verbs of `percept`, each with its one-line help and the part's executable that runs it
// (docs/architecture.md, "How verbs are loaded"). `percept` itself links no part: --help,
// --version and the usage errors before a verb load nothing, and a verb loads only its part.
// verb_table_test checks that the names and help lines equal what the parts register.
#include <array>

namespace percept::cli {

struct VerbEntry {
  const char* name;
  const char* description;
  const char* program;  // a companion executable (percept/core/companion.hpp)
};

extern const std::array<VerbEntry, 11> verb_table;

}  // namespace percept::cli
