#include "percept/core/cli.hpp"

#include <iostream>

#include "percept/core/errors.hpp"
#include "percept/core/json_output.hpp"

namespace percept::cli {
namespace {
Globals the_globals;
}

const Globals& globals() { return the_globals; }
Globals& mutable_globals() { return the_globals; }

CLI::App* add_verb(CLI::App& parent, const std::string& name, const std::string& description) {
  CLI::App* verb = parent.add_subcommand(name, description);
  verb->fallthrough();
  return verb;
}

CLI::App* add_unbuilt_verb(CLI::App& parent, const std::string& name,
                           const std::string& description, int issue) {
  const std::string issue_ref = "issue #" + std::to_string(issue);
  CLI::App* verb = add_verb(parent, name, description + " (not built yet: " + issue_ref + ")");
  // --help must exit 2 for an unbuilt verb: no help flag, no fallthrough to the global one, so
  // every argument is an extra and the callback runs.
  verb->set_help_flag();
  verb->fallthrough(false);
  verb->allow_extras();
  std::string full_name = parent.get_parent() ? parent.get_name() + " " + name : name;
  verb->callback([full_name, issue_ref] {
    throw UsageError("'percept " + full_name + "' is not built yet (" + issue_ref + ")");
  });
  return verb;
}

void print_result(const nlohmann::json& result, const std::string& text) {
  if (globals().json)
    json_output::emit(std::cout, result);
  else
    std::cout << text << (text.empty() || text.back() == '\n' ? "" : "\n") << std::flush;
}

}  // namespace percept::cli
