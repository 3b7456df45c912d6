#pragma once
// Runs a program and captures what it printed, for tests of the command line and servers.
#include <string>
#include <vector>

namespace percept::test {

struct ProcessResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// Runs `program` with `args` (no shell), optional standard input text, and waits for it.
ProcessResult run_process(const std::string& program, const std::vector<std::string>& args,
                          const std::string& stdin_text = "");

// Runs the percept executable of this build.
ProcessResult run_percept(const std::vector<std::string>& args, const std::string& stdin_text = "");

}  // namespace percept::test
