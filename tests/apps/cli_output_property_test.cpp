// End to end, one property for every command and every output flag: a run touches nothing
// but its documented outputs.
//
// Each command runs in a scratch tree holding its inputs and a few files of the user's
// (foreign files: notes, a hidden file, `<output>.tmp` beside each output). The whole tree
// is snapshotted (relative path -> type and bytes) before and after:
// - a normal run exits 0, changes or removes no input and no foreign file, and its only new
//   entries are the command's documented outputs;
// - a run with one output pointed at one of the command's inputs (or, for a directory
//   output, at an existing file) exits 2 and leaves the tree exactly as it was.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "cli_process.hpp"

namespace bioloc::test {
namespace {

using Args = std::vector<std::string>;
using Outputs = std::map<std::string, fs::path>;  // output flag -> path

std::string str(const fs::path& p) { return p.string(); }

/// One command with its inputs and outputs, all relative to the scratch tree's root.
struct CommandUnderTest {
  /// Puts the inputs (and any input-side foreign files) into the tree.
  std::function<void(const fs::path& root)> setup;
  /// The command line, with the outputs given.
  std::function<Args(const fs::path& root, const Outputs& outputs)> args;
  /// Output flag -> its path in a normal run.
  std::map<std::string, std::string> outputs;
  /// Which output flags are directories (the rest are files).
  std::set<std::string> directory_flags;
  /// Shell patterns (fnmatch, FNM_PATHNAME) of every entry a normal run may create.
  std::vector<std::string> may_create;
  /// Entries a normal run must create.
  std::vector<std::string> must_create;
  /// The files the command reads: each output is pointed at each of them in turn.
  std::vector<std::string> inputs;
};

Outputs defaultOutputs(const CommandUnderTest& c, const fs::path& root) {
  Outputs o;
  for (const auto& [flag, path] : c.outputs) o[flag] = root / path;
  return o;
}

/// A fresh tree: the command's inputs, then the foreign files.
void buildTree(const CommandUnderTest& c, const fs::path& root) {
  c.setup(root);
  writeBytes(root / "notes.txt", "the user's notes\n");
  writeBytes(root / ".hidden", "the user's hidden file\n");
  fs::create_directories(root / "sub");
  writeBytes(root / "sub" / "deep.txt", "deeper\n");
  for (const auto& [flag, path] : c.outputs) {
    const fs::path p = root / path;
    fs::create_directories(p.parent_path());
    writeBytes(p.string() + ".tmp", "the user's file named like a temp file\n");
  }
}

std::string commandLine(const Args& args) {
  std::string s = "bioloc";
  for (const std::string& a : args) s += " " + a;
  return s;
}

void checkWritesOnlyItsOutputs(const CommandUnderTest& c) {
  ScratchDir tmp;
  const fs::path root = tmp.file("tree");
  fs::create_directories(root);
  buildTree(c, root);
  const TreeSnapshot before = snapshotTree(root);
  const Args args = c.args(root, defaultOutputs(c, root));
  SCOPED_TRACE(commandLine(args));
  const ProcessResult r = bioloc(args);
  ASSERT_TRUE(r.exited && r.exit_code == 0) << r.describe();
  const TreeSnapshot after = snapshotTree(root);
  EXPECT_EQ(treeChanges(before, after, c.may_create), "");
  for (const std::string& path : c.must_create) {
    EXPECT_EQ(after.count(path), 1u) << "not written: " << path;
  }
  // Nothing beside the tree either (staging directories live beside their target).
  EXPECT_EQ(entryNames(tmp.path()), std::set<std::string>{"tree"});
}

void checkRefusesItsInputsAsOutputs(const CommandUnderTest& c) {
  ASSERT_FALSE(c.inputs.empty() && c.directory_flags.empty());
  for (const auto& [flag, default_path] : c.outputs) {
    std::vector<std::string> targets = c.inputs;
    // A directory output is also never put in place of an existing file.
    if (c.directory_flags.count(flag) != 0) targets.push_back("notes.txt");
    for (const std::string& target : targets) {
      ScratchDir tmp;
      const fs::path root = tmp.file("tree");
      fs::create_directories(root);
      buildTree(c, root);
      const TreeSnapshot before = snapshotTree(root);
      Outputs outputs = defaultOutputs(c, root);
      outputs[flag] = root / target;
      const Args args = c.args(root, outputs);
      SCOPED_TRACE(commandLine(args));
      const ProcessResult r = bioloc(args);
      EXPECT_TRUE(r.exited && r.exit_code == 2) << r.describe();
      EXPECT_EQ(treeChanges(before, snapshotTree(root)), "");
      EXPECT_EQ(entryNames(tmp.path()), std::set<std::string>{"tree"});
    }
  }
}

// ---------------------------------------------------------------------------------------
// The commands
// ---------------------------------------------------------------------------------------

/// The short case in root/case (all six files), for the commands that read a case.
void setupCase(const fs::path& root) { copyShortCase(root / "case"); }

CommandUnderTest localizeCommand() {
  CommandUnderTest c;
  c.setup = setupCase;
  c.args = [](const fs::path& root, const Outputs& o) {
    const fs::path k = root / "case";
    return Args{"localize",
                "--map",
                str(k / "map.yaml"),
                "--log",
                str(k / "run.log"),
                "--landmarks",
                str(k / "landmarks.txt"),
                "--method",
                "posecell",
                "--initial-pose",
                shortCaseInitialPose(),
                "--seed",
                "1",
                "--quiet",
                "--output",
                str(o.at("--output")),
                "--events",
                str(o.at("--events")),
                "--summary-json",
                str(o.at("--summary-json"))};
  };
  c.outputs = {{"--output", "out/est.tum"},
               {"--events", "out/events.csv"},
               {"--summary-json", "out/summary.json"}};
  c.may_create = {"out/est.tum", "out/events.csv", "out/summary.json"};
  c.must_create = c.may_create;
  c.inputs = {"case/map.yaml", "case/map.pgm", "case/run.log", "case/landmarks.txt"};
  return c;
}

CommandUnderTest localizeCaseCommand() {
  CommandUnderTest c;
  c.setup = setupCase;
  c.args = [](const fs::path& root, const Outputs& o) {
    return Args{"localize", "--case", str(root / "case"), "--method", "mcl",
                "--seed",   "1",      "--quiet",          "--output", str(o.at("--output"))};
  };
  c.outputs = {{"--output", "out/est.tum"}};
  c.may_create = {"out/est.tum"};
  c.must_create = c.may_create;
  c.inputs = {"case/map.yaml", "case/map.pgm", "case/run.log", "case/meta.json",
              "case/landmarks.txt"};
  return c;
}

CommandUnderTest evaluateCommand() {
  CommandUnderTest c;
  c.setup = [](const fs::path& root) {
    copyShortCase(root / "case");
    copyFile(root / "case" / "groundtruth.tum", root / "in" / "est.tum");  // a perfect estimate
  };
  c.args = [](const fs::path& root, const Outputs& o) {
    return Args{"evaluate",
                "--estimate",
                str(root / "in" / "est.tum"),
                "--groundtruth",
                str(root / "case" / "groundtruth.tum"),
                "--meta",
                str(root / "case" / "meta.json"),
                "--json",
                str(o.at("--json"))};
  };
  c.outputs = {{"--json", "out/result.json"}};
  c.may_create = {"out/result.json"};
  c.must_create = c.may_create;
  c.inputs = {"in/est.tum", "case/groundtruth.tum", "case/meta.json"};
  return c;
}

CommandUnderTest compareCommand() {
  CommandUnderTest c;
  c.setup = [](const fs::path& root) {
    setupCase(root);
    fs::create_directories(root / "out" / "results");
    writeBytes(root / "out" / "results" / "notes.txt", "the user's notes in the output\n");
  };
  c.args = [](const fs::path& root, const Outputs& o) {
    return Args{
        "compare", "--case",     str(root / "case"), "--methods", "posecell,mcl",       "--runs",
        "1",       "--no-plots", "--quiet",          "--output",  str(o.at("--output"))};
  };
  c.outputs = {{"--output", "out/results"}};
  c.directory_flags = {"--output"};
  c.may_create = {"out/results/*-run1.tum",
                  "out/results/*-run1-errors.csv",
                  "out/results/*-run1-events.csv",
                  "out/results/*-run1-status.csv",
                  "out/results/results.json",
                  "out/results/results.csv",
                  "out/results/*.png"};
  c.must_create = {"out/results/results.json",
                   "out/results/results.csv",
                   "out/results/posecell-run1.tum",
                   "out/results/mcl-run1.tum",
                   "out/results/posecell-run1-errors.csv",
                   "out/results/mcl-run1-errors.csv",
                   "out/results/posecell-run1-status.csv",
                   "out/results/mcl-run1-status.csv"};
  c.inputs = {"case/map.yaml", "case/map.pgm", "case/run.log", "case/meta.json",
              "case/landmarks.txt"};
  return c;
}

CommandUnderTest mapFromLogCommand() {
  CommandUnderTest c;
  c.setup = [](const fs::path& root) {
    copyFile(shortCase() / "run.log", root / "in" / "run.log");
    copyFile(shortCase() / "groundtruth.tum", root / "in" / "groundtruth.tum");
    fs::create_directories(root / "out" / "m");
    writeBytes(root / "out" / "m" / "notes.txt", "the user's notes in the output\n");
  };
  c.args = [](const fs::path& root, const Outputs& o) {
    return Args{"map",
                "--log",
                str(root / "in" / "run.log"),
                "--poses",
                str(root / "in" / "groundtruth.tum"),
                "--output",
                str(o.at("--output"))};
  };
  c.outputs = {{"--output", "out/m"}};
  c.directory_flags = {"--output"};
  c.may_create = {"out/m/map.yaml", "out/m/map.pgm", "out/m/landmarks.txt"};
  c.must_create = c.may_create;
  c.inputs = {"in/run.log", "in/groundtruth.tum"};
  return c;
}

CommandUnderTest mapFromOctomapCommand() {
  CommandUnderTest c;
  c.setup = [](const fs::path& root) {
    copyFile(bundled("octomap/geb079.bt"), root / "in" / "geb079.bt");
  };
  c.args = [](const fs::path& root, const Outputs& o) {
    return Args{"map", "--octomap", str(root / "in" / "geb079.bt"), "--z-min", "0.2", "--z-max",
                "1.5", "--output",  str(o.at("--output"))};
  };
  c.outputs = {{"--output", "out/m"}};
  c.directory_flags = {"--output"};
  c.may_create = {"out/m", "out/m/map.yaml", "out/m/map.pgm"};
  c.must_create = c.may_create;
  c.inputs = {"in/geb079.bt"};
  return c;
}

CommandUnderTest simulateCommand() {
  CommandUnderTest c;
  c.setup = [](const fs::path& root) { fs::create_directories(root / "out"); };
  c.args = [](const fs::path&, const Outputs& o) {
    return shortCaseSimulateArgs(o.at("--output"));
  };
  c.outputs = {{"--output", "out/case"}};
  c.directory_flags = {"--output"};
  c.may_create = {"out/case",         "out/case/map.yaml",        "out/case/map.pgm",
                  "out/case/run.log", "out/case/groundtruth.tum", "out/case/meta.json"};
  c.must_create = c.may_create;
  return c;
}

CommandUnderTest convertRadishCommand() {
  CommandUnderTest c;
  c.setup = [](const fs::path& root) {
    copyFile(bundled("radish/freiburg-101-corrected.log.gz"), root / "in" / "fr101.log.gz");
  };
  c.args = [](const fs::path& root, const Outputs& o) {
    return Args{"convert", "radish", str(root / "in" / "fr101.log.gz"), "--output",
                str(o.at("--output"))};
  };
  c.outputs = {{"--output", "out/case"}};
  c.directory_flags = {"--output"};
  c.may_create = {"out/case",         "out/case/map.yaml",        "out/case/map.pgm",
                  "out/case/run.log", "out/case/groundtruth.tum", "out/case/meta.json"};
  c.must_create = c.may_create;
  c.inputs = {"in/fr101.log.gz"};
  return c;
}

CommandUnderTest projectScanCommand() {
  CommandUnderTest c;
  c.setup = [](const fs::path& root) {
    fs::create_directories(root / "in");
    writeBytes(root / "in" / "cloud.dat", smallCloudText());
  };
  c.args = [](const fs::path& root, const Outputs& o) {
    return Args{"project-scan", str(root / "in" / "cloud.dat"),
                "--z-min",      "0.2",
                "--z-max",      "1.5",
                "--beams",      "90",
                "--output",     str(o.at("--output")),
                "--points",     str(o.at("--points"))};
  };
  c.outputs = {{"--output", "out/scan.csv"}, {"--points", "out/points.csv"}};
  c.may_create = {"out/scan.csv", "out/points.csv"};
  c.must_create = c.may_create;
  c.inputs = {"in/cloud.dat"};
  return c;
}

// ---------------------------------------------------------------------------------------

TEST(OutputProperty, LocalizeWritesOnlyItsOutputs) { checkWritesOnlyItsOutputs(localizeCommand()); }
TEST(OutputProperty, LocalizeRefusesEachInputAsEachOutput) {
  checkRefusesItsInputsAsOutputs(localizeCommand());
}

TEST(OutputProperty, LocalizeCaseWritesOnlyItsOutput) {
  checkWritesOnlyItsOutputs(localizeCaseCommand());
}
TEST(OutputProperty, LocalizeCaseRefusesEachCaseFileAsOutput) {
  checkRefusesItsInputsAsOutputs(localizeCaseCommand());
}

TEST(OutputProperty, EvaluateWritesOnlyItsJson) { checkWritesOnlyItsOutputs(evaluateCommand()); }
TEST(OutputProperty, EvaluateRefusesEachInputAsJson) {
  checkRefusesItsInputsAsOutputs(evaluateCommand());
}

TEST(OutputProperty, CompareWritesOnlyItsResults) { checkWritesOnlyItsOutputs(compareCommand()); }
TEST(OutputProperty, CompareRefusesEachCaseFileAsOutput) {
  checkRefusesItsInputsAsOutputs(compareCommand());
}

TEST(OutputProperty, MapFromALogWritesOnlyTheMap) {
  checkWritesOnlyItsOutputs(mapFromLogCommand());
}
TEST(OutputProperty, MapFromALogRefusesEachInputAsOutput) {
  checkRefusesItsInputsAsOutputs(mapFromLogCommand());
}

TEST(OutputProperty, MapFromAnOctomapWritesOnlyTheMap) {
  checkWritesOnlyItsOutputs(mapFromOctomapCommand());
}
TEST(OutputProperty, MapFromAnOctomapRefusesItsInputAsOutput) {
  checkRefusesItsInputsAsOutputs(mapFromOctomapCommand());
}

TEST(OutputProperty, SimulateWritesOnlyTheCase) { checkWritesOnlyItsOutputs(simulateCommand()); }
TEST(OutputProperty, SimulateRefusesAFileAsOutput) {
  checkRefusesItsInputsAsOutputs(simulateCommand());
}

TEST(OutputProperty, ConvertRadishWritesOnlyTheCase) {
  checkWritesOnlyItsOutputs(convertRadishCommand());
}
TEST(OutputProperty, ConvertRadishRefusesItsLogAsOutput) {
  checkRefusesItsInputsAsOutputs(convertRadishCommand());
}

TEST(OutputProperty, ProjectScanWritesOnlyItsScanAndPoints) {
  checkWritesOnlyItsOutputs(projectScanCommand());
}
TEST(OutputProperty, ProjectScanRefusesItsCloudAsEitherOutput) {
  checkRefusesItsInputsAsOutputs(projectScanCommand());
}

}  // namespace
}  // namespace bioloc::test
