// percept: parses the global flags and the verb, then hands the whole command line to the
// part's executable that runs the verb (execv: same PID, same environment; verb_table.hpp).
#include "percept/core/main.hpp"
#include "percept/core/companion.hpp"
#include "verb_table.hpp"

int main(int argc, char** argv) {
  return percept::cli::run_main(argc, argv, [](CLI::App& app) {
    for (const auto& verb : percept::cli::verb_table)
      percept::cli::add_forwarding_verb(app, verb.name, verb.description, verb.program);
  });
}
