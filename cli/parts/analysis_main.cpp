// percept-analysis: the analysis part's verbs (cli/verb_table.cpp), started by `percept`.
#include "percept/analysis/commands.hpp"
#include "percept/core/main.hpp"
#include "percept/server/task_kind.hpp"

int main(int argc, char** argv) {
  // The task kinds' results.json blocks and report sections (forced choices, ...).
  percept::server::register_kind_analyses();
  return percept::cli::run_main(argc, argv, percept::analysis::register_commands);
}
