// bioloc: global localization on 2D maps from LiDAR. The CLI is thin: each subcommand
// lives in its own cmd_*.cpp and calls the libraries.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <new>

#include "bioloc/core/error.hpp"
#include "bioloc/io/signal_cleanup.hpp"
#include "command_registry.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "bioloc: global localization of a mobile robot on a 2D map from LiDAR, with a\n"
      "pose-cell attractor network (Zhuang et al.) and a Monte Carlo Localization baseline.\n"
      "Run `bioloc <command> --help` for each command's options."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "bioloc 0.1.0");

  bioloc::cli::CommandRegistry registry;
  bioloc::cli::registerInfo(app, registry);
  bioloc::cli::registerSimulate(app, registry);
  bioloc::cli::registerLocalize(app, registry);
  bioloc::cli::registerEvaluate(app, registry);
  bioloc::cli::registerCompare(app, registry);
  bioloc::cli::registerMap(app, registry);
  bioloc::cli::registerConvert(app, registry);
  bioloc::cli::registerProjectScan(app, registry);

  // Exit codes (docs/ROBUSTNESS.md): 0 ok, 1 runtime failure, 2 bad input or usage,
  // 3 resource limit; SIGINT/SIGTERM/SIGHUP remove bioloc's temp files, then end the
  // process as the signal would have.
  bioloc::io::installSignalCleanup();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" that exit 0; every real one is a usage error,
    // reported on one line like every other error.
    if (e.get_exit_code() == 0) return app.exit(e);
    std::fprintf(stderr, "bioloc: error: %s (see --help)\n", e.what());
    return 2;
  }
  try {
    for (const auto& [sub, run] : registry.commands()) {
      if (sub->parsed()) return run();
    }
  } catch (const bioloc::InputError& e) {
    std::fprintf(stderr, "bioloc: error: %s\n", e.what());
    return 2;
  } catch (const bioloc::ConfigError& e) {
    std::fprintf(stderr, "bioloc: invalid configuration: %s\n", e.what());
    return 2;
  } catch (const bioloc::OutputPathError& e) {
    std::fprintf(stderr, "bioloc: error: output %s\n", e.what());
    return 2;
  } catch (const bioloc::WriteError& e) {
    std::fprintf(stderr, "bioloc: error: writing %s\n", e.what());
    return 1;
  } catch (const bioloc::ResourceLimitError& e) {
    std::fprintf(stderr, "bioloc: error: resource limit: %s\n", e.what());
    return 3;
  } catch (const std::filesystem::filesystem_error& e) {
    // Not "filesystem error: ... [path]": the path first, as every other error.
    std::fprintf(stderr, "bioloc: error: %s: %s\n", e.path1().string().c_str(),
                 e.code().message().c_str());
    return 2;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "bioloc: error: out of memory\n");
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bioloc: error: %s\n", e.what());
    return 1;
  }
  return 1;
}
