// percept-render: the render part's verbs (cli/verb_table.cpp), started by `percept`.
#include "percept/core/main.hpp"
#include "percept/render/commands.hpp"

int main(int argc, char** argv) {
  return percept::cli::run_main(argc, argv, percept::render::register_commands);
}
