#include "percept/core/main.hpp"

#include <iostream>
#include <string>

#include "percept/core/cli.hpp"
#include "percept/core/companion.hpp"
#include "percept/core/errors.hpp"
#include "percept/core/json_output.hpp"
#include "percept/core/log.hpp"
#include "percept/core/progress.hpp"
#include "percept/core/version.hpp"

namespace percept::cli {
namespace {

// One clear sentence on stderr (and, with --json, one error object on stdout).
int fail(const std::string& message, int code) {
  std::cerr << "percept: " << message << '\n';
  if (globals().json) json_output::emit(std::cout, {{"error", message}, {"exit_code", code}});
  return code;
}

std::string first_line(std::string text) {
  const auto newline = text.find('\n');
  if (newline != std::string::npos) text.resize(newline);
  return text;
}

}  // namespace

int run_main(int argc, char** argv, RegisterVerbs register_verbs) {
  set_command_line(argc, argv);
  CLI::App app{
      "Percept: perceptual evaluation of temporally coherent stylization of 3D "
      "animations.",
      "percept"};
  app.set_version_flag("--version", "percept " + version_stamp());
  auto& the_globals = mutable_globals();
  app.add_flag("--json", the_globals.json, "Print exactly one JSON object on stdout");
  app.add_flag("-q,--quiet", the_globals.quiet, "No progress output, errors only");
  app.add_flag("-v,--verbose", the_globals.verbose, "Debug messages on stderr");
  app.require_subcommand(0, 1);
  app.fallthrough();
  app.parse_complete_callback([&the_globals] {
    Progress::set_quiet(the_globals.quiet);
    log::set_level(the_globals.quiet     ? log::Level::error
                   : the_globals.verbose ? log::Level::debug
                                         : log::Level::info);
  });

  register_verbs(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    try {
      forward_chosen_verb(app);  // the help of a verb another executable runs is that one's
    } catch (const std::exception& e) {
      return fail(e.what(), 1);
    }
    std::cout << app.help();
    return 0;
  } catch (const CLI::CallForAllHelp&) {
    std::cout << app.help("", CLI::AppFormatMode::All);
    return 0;
  } catch (const CLI::CallForVersion& e) {
    std::cout << e.what() << '\n';
    return 0;
  } catch (const CLI::ExtrasError& e) {
    // Before any verb, a bare word is a verb we do not know.
    const auto extras = app.remaining();
    if (app.get_subcommands().empty() && !extras.empty() && extras.front().rfind('-', 0) != 0)
      return fail("unknown verb '" + extras.front() + "'; see 'percept --help'", 2);
    return fail(first_line(e.what()), 2);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    return fail(first_line(e.what()), 2);
  } catch (const UsageError& e) {
    return fail(e.what(), 2);
  } catch (const std::exception& e) {
    return fail(e.what(), 1);
  }
  if (app.get_subcommands().empty()) return fail("no verb given; see 'percept --help'", 2);
  return 0;
}

}  // namespace percept::cli
