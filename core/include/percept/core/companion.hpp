#pragma once
// The programs and modules that ship with `percept` (docs/architecture.md, "How verbs are
// loaded"): each verb's part runs in its own executable, and heavy libraries a verb needs only
// sometimes (OpenCV's DFT, OpenImageIO's rarer formats) sit in dlopen'ed modules, so that a
// verb loads only what it uses.
#include <filesystem>
#include <string>

#include <CLI/CLI.hpp>

namespace percept {

// Where a companion file is: next to the running executable (the build tree, and the
// companions themselves), else <prefix>/libexec/percept beside <prefix>/bin, else the build
// tree this binary was built in. Throws RuntimeError naming the places looked in.
std::filesystem::path companion_path(const std::string& file);

// A symbol of a companion module, dlopen'ed once per call site (the caller keeps it).
// Throws RuntimeError naming the module when it cannot be loaded.
void* companion_symbol(const std::string& module_file, const char* symbol);

namespace cli {

// The command line as main() received it; forwarding verbs hand it on unchanged.
void set_command_line(int argc, char** argv);

// Adds a verb that runs in the companion executable `program`: it parses nothing itself and,
// when chosen, replaces this process by `program` with the same arguments (execv: same PID,
// same environment), which parses the whole command line again with the verb's real options.
CLI::App* add_forwarding_verb(CLI::App& parent, const std::string& name,
                              const std::string& description, const std::string& program);

// When a help flag came before a forwarded verb (`percept -h metric`), the parse stops before
// the verb's callback: this hands the command line on as the callback would have. Returns when
// no forwarded verb was chosen.
void forward_chosen_verb(const CLI::App& app);

}  // namespace cli
}  // namespace percept
