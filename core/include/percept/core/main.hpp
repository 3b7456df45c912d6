#pragma once
// The one main routine of `percept` and of every part's executable (docs/cli.md): the global
// flags, the parse, --help/--version, and the exit codes and --json error object of a failure.
#include <CLI/CLI.hpp>

namespace percept::cli {

using RegisterVerbs = void (*)(CLI::App&);

// Builds the `percept` command line, lets `register_verbs` add the verbs, parses and runs.
int run_main(int argc, char** argv, RegisterVerbs register_verbs);

}  // namespace percept::cli
