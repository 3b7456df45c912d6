// percept-study: the study part's verbs (cli/verb_table.cpp), started by `percept`.
#include "percept/core/main.hpp"
#include "percept/study/commands.hpp"

int main(int argc, char** argv) {
  return percept::cli::run_main(argc, argv, percept::study::register_commands);
}
