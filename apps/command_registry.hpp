#pragma once

#include <functional>
#include <utility>
#include <vector>

namespace CLI {
class App;
}

namespace bioloc::cli {

/// @brief Runs a parsed subcommand and returns the process exit code.
using CommandRunner = std::function<int()>;

/// @brief Subcommands registered on the top-level CLI::App, each with the code that runs it.
///
/// Registration only declares options; nothing runs until main() has parsed the whole
/// command line, so a usage error never leaves half-done work behind.
class CommandRegistry {
 public:
  /// @brief Remember that `run` executes when subcommand `sub` was given.
  void add(CLI::App* sub, CommandRunner run) { commands_.emplace_back(sub, std::move(run)); }
  /// @brief All registered subcommands in registration order.
  [[nodiscard]] const std::vector<std::pair<CLI::App*, CommandRunner>>& commands() const {
    return commands_;
  }

 private:
  std::vector<std::pair<CLI::App*, CommandRunner>> commands_;
};

/// @brief `bioloc info MAP|LOG|CASE`.
void registerInfo(CLI::App& app, CommandRegistry& registry);

/// @brief `bioloc simulate --world W --scenario S --output DIR ...`.
void registerSimulate(CLI::App& app, CommandRegistry& registry);
/// @brief `bioloc localize --map MAP --log LOG --method posecell|mcl --output EST.tum`.
void registerLocalize(CLI::App& app, CommandRegistry& registry);
/// @brief `bioloc evaluate --estimate EST.tum --groundtruth GT.tum [--meta META.json]`.
void registerEvaluate(CLI::App& app, CommandRegistry& registry);
/// @brief `bioloc compare --case DIR [--methods posecell,mcl] [--runs K] --output DIR`.
void registerCompare(CLI::App& app, CommandRegistry& registry);
/// @brief `bioloc map --log LOG --poses truepos|laser|GT.tum --resolution R --output DIR`.
void registerMap(CLI::App& app, CommandRegistry& registry);
/// @brief `bioloc convert radish CORRECTED.log[.gz] --output DIR [--kidnap N]`.
void registerConvert(CLI::App& app, CommandRegistry& registry);
/// @brief `bioloc project-scan CLOUD|DIR --z-min A --z-max B --output SCAN.csv|RUN.log ...`.
void registerProjectScan(CLI::App& app, CommandRegistry& registry);

}  // namespace bioloc::cli
