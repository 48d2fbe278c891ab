#pragma once

// Runs a helper program (the plotting scripts) with an argument vector, never a shell.

#include <filesystem>
#include <string>
#include <vector>

namespace bioloc::cli {

/// @brief How a child process ended.
struct ChildExit {
  bool started = false;  ///< false: the program could not be run at all
  int exit_code = -1;    ///< its exit status, when it exited
  int signal = 0;        ///< the signal that ended it, or 0
};

/// @brief Runs `argv[0]` (looked up on PATH when it has no slash) with `argv` and waits.
/// With `quiet`, its stdout and stderr go to /dev/null. `environment` entries
/// ("NAME=value") replace the same names in this process's environment for the child. No
/// shell is involved, so no character of an argument is ever interpreted.
ChildExit runChild(const std::vector<std::string>& argv, bool quiet,
                   const std::vector<std::string>& environment = {});

/// @brief A script of bioloc's: beside an installed binary (`<prefix>/share/bioloc/scripts`),
/// else in the source tree this binary was built from. Empty when neither has it.
std::filesystem::path findScript(const std::string& name);

/// @brief The directory holding bioloc's Python package, for a child's PYTHONPATH: the
/// build tree's `<build>/python` beside a built binary, else an installed
/// `<prefix>/lib/python3/dist-packages`. Empty when neither has it.
std::filesystem::path findPythonModuleDir();

}  // namespace bioloc::cli
