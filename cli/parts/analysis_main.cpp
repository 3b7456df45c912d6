// percept-analysis: the analysis part's verbs (cli/verb_table.cpp), started by `percept`.
#include "percept/analysis/commands.hpp"
#include "percept/core/main.hpp"

int main(int argc, char** argv) {
  return percept::cli::run_main(argc, argv, percept::analysis::register_commands);
}
