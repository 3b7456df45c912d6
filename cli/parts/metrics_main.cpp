// percept-metrics: the metrics part's verbs (cli/verb_table.cpp), started by `percept`.
#include "percept/core/main.hpp"
#include "percept/metrics/commands.hpp"

int main(int argc, char** argv) {
  return percept::cli::run_main(argc, argv, percept::metrics::register_commands);
}
