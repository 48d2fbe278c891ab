#include "child_process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <system_error>

extern char** environ;

namespace bioloc::cli {

namespace fs = std::filesystem;

namespace {

// This process's environment with `overrides` replacing the entries of the same names.
std::vector<std::string> childEnvironment(const std::vector<std::string>& overrides) {
  std::vector<std::string> out;
  const auto nameOf = [](const std::string& entry) { return entry.substr(0, entry.find('=')); };
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry(*e);
    bool replaced = false;
    for (const std::string& o : overrides) replaced = replaced || nameOf(o) == nameOf(entry);
    if (!replaced) out.push_back(entry);
  }
  out.insert(out.end(), overrides.begin(), overrides.end());
  return out;
}

fs::path executableDir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path{} : exe.parent_path();
}

}  // namespace

ChildExit runChild(const std::vector<std::string>& argv, bool quiet,
                   const std::vector<std::string>& environment) {
  ChildExit result;
  if (argv.empty()) return result;
  const std::vector<std::string> env_entries = childEnvironment(environment);
  std::vector<char*> env;
  env.reserve(env_entries.size() + 1);
  for (const std::string& e : env_entries) env.push_back(const_cast<char*>(e.c_str()));
  env.push_back(nullptr);
  std::vector<char*> args;
  args.reserve(argv.size() + 1);
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (quiet) {
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  }
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), env.data());
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return result;
  result.started = true;
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return result;
  }
  if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
  return result;
}

fs::path findScript(const std::string& name) {
  std::error_code ec;
  const fs::path exe_dir = executableDir();
  if (!exe_dir.empty()) {
    const fs::path installed = exe_dir.parent_path() / "share" / "bioloc" / "scripts" / name;
    if (fs::is_regular_file(installed, ec)) return installed;
  }
#ifdef BIOLOC_SCRIPTS_DIR
  const fs::path source = fs::path(BIOLOC_SCRIPTS_DIR) / name;
  if (fs::is_regular_file(source, ec)) return source;
#endif
  return {};
}

fs::path findPythonModuleDir() {
  const fs::path exe_dir = executableDir();
  if (exe_dir.empty()) return {};
  std::error_code ec;
  for (const fs::path& dir : {exe_dir.parent_path() / "python",
                              exe_dir.parent_path() / "lib" / "python3" / "dist-packages"}) {
    if (fs::is_regular_file(dir / "bioloc" / "__init__.py", ec)) return dir;
  }
  return {};
}

}  // namespace bioloc::cli
