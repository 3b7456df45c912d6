#include "percept/core/companion.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <map>
#include <vector>

#include "percept/core/errors.hpp"

namespace fs = std::filesystem;

namespace percept {
namespace {

std::vector<char*> command_line;
std::map<const CLI::App*, std::string> forwarded;  // forwarding verb → its program

[[noreturn]] void exec_companion(const std::string& program) {
  const fs::path path = companion_path(program);
  std::cout.flush();
  if (command_line.empty()) throw RuntimeError("no command line to hand to " + program);
  execv(path.c_str(), command_line.data());
  throw RuntimeError("cannot start '" + path.string() + "': " + std::strerror(errno));
}

std::vector<fs::path> companion_dirs() {
  std::vector<fs::path> dirs;
  std::error_code no_exe;
  const fs::path exe = fs::read_symlink("/proc/self/exe", no_exe);
  if (!no_exe) {
    dirs.push_back(exe.parent_path());
    dirs.push_back(exe.parent_path().parent_path() / "libexec/percept");
  }
  dirs.emplace_back(PERCEPT_BUILD_COMPANION_DIR);
  return dirs;
}

}  // namespace

fs::path companion_path(const std::string& file) {
  std::string looked;
  for (const auto& dir : companion_dirs()) {
    std::error_code ec;
    if (fs::is_regular_file(dir / file, ec)) return dir / file;
    looked += (looked.empty() ? "" : ", ") + dir.string();
  }
  throw RuntimeError("cannot find '" + file + "', part of percept, in " + looked +
                     "; reinstall percept");
}

void* companion_symbol(const std::string& module_file, const char* symbol) {
  const fs::path path = companion_path(module_file);
  void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  void* found = module ? dlsym(module, symbol) : nullptr;
  if (!found)
    throw RuntimeError("cannot load '" + path.string() + "', part of percept: " + dlerror());
  return found;
}

namespace cli {

void set_command_line(int argc, char** argv) { command_line.assign(argv, argv + argc + 1); }

CLI::App* add_forwarding_verb(CLI::App& parent, const std::string& name,
                              const std::string& description, const std::string& program) {
  CLI::App* verb = parent.add_subcommand(name, description);
  // Everything after the verb (its options, --help and the global flags included) is the
  // program's to parse: no help flag, nothing handed up to the parent, the rest left over.
  verb->set_help_flag();
  verb->fallthrough(false);
  verb->prefix_command();
  verb->allow_extras();
  verb->callback([program] { exec_companion(program); });
  forwarded[verb] = program;
  return verb;
}

void forward_chosen_verb(const CLI::App& app) {
  for (const CLI::App* chosen = &app;;) {
    const auto subcommands = chosen->get_subcommands();
    if (subcommands.empty()) return;
    chosen = subcommands.front();
    if (const auto it = forwarded.find(chosen); it != forwarded.end()) exec_companion(it->second);
  }
}

}  // namespace cli
}  // namespace percept
