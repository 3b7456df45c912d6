#pragma once
// Runs an external program (ffmpeg) without a shell and captures its stderr.
#include <string>
#include <vector>

namespace percept::render {

struct ProcessOutcome {
  int exit_code = -1;
  std::string error_output;
};

// Throws RuntimeError when the program cannot be started.
ProcessOutcome run_program(const std::string& program, const std::vector<std::string>& args);

}  // namespace percept::render
