#include "percept/core/cli.hpp"
#include "percept/server/commands.hpp"
#include "server_commands.hpp"

namespace percept::server {

void register_commands(CLI::App& app) {
  add_serve_command(app);
  add_export_command(app);
}

}  // namespace percept::server
