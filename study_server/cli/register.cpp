#include "percept/core/cli.hpp"
#include "percept/server/commands.hpp"

namespace percept::server {

void register_commands(CLI::App& app) {
  cli::add_unbuilt_verb(app, "serve", "Serve a ranking study over HTTP (SQLite storage)", 8);
  cli::add_unbuilt_verb(app, "export", "Export the responses of a study database", 8);
}

}  // namespace percept::server
