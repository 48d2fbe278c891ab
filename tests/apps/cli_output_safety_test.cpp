// End to end: what the CLI does with dangerous output paths, failed writes and bad
// options (docs/ROBUSTNESS.md, "Outputs"). Exit codes: 0 ok, 1 runtime failure (a write
// fails), 2 bad input or usage (a refused output path among them), 3 resource limit.
//
// Every test that could lose data if bioloc got it wrong runs on copies in a scratch
// directory, never on the bundled data; the tests that must name a system path (/dev/null,
// /dev/stdout) first try the same kind of file in a scratch directory, and put the system
// path back if a faulty bioloc replaced it.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "cli_process.hpp"

namespace bioloc::test {
namespace {

using Args = std::vector<std::string>;

std::string str(const fs::path& p) { return p.string(); }

bool exitedWith(const ProcessResult& r, int code) { return r.exited && r.exit_code == code; }

/// `localize` on the case in `case_dir` (map.yaml + run.log), tracking from its true
/// initial pose, deterministic (--seed 1, --threads 1). `quiet` false keeps the progress
/// line, to see whether the run started.
Args localizeArgs(const fs::path& case_dir, const fs::path& output, bool quiet = true) {
  Args a{"localize",
         "--map",
         str(case_dir / "map.yaml"),
         "--log",
         str(case_dir / "run.log"),
         "--method",
         "posecell",
         "--initial-pose",
         shortCaseInitialPose(),
         "--seed",
         "1",
         "--threads",
         "1",
         "--output",
         str(output)};
  if (quiet) a.push_back("--quiet");
  return a;
}

/// Whether the run got as far as localizing: the progress line and the summary both say
/// "scans".
bool ranLocalization(const ProcessResult& r) { return contains(r.output, "scans"); }

/// The bytes `localize` writes for the short case (localizeArgs), from a run to a plain file.
const std::string& referenceEstimate() {
  static const std::string bytes = [] {
    ScratchDir tmp;
    const ProcessResult r = bioloc(localizeArgs(shortCase(), tmp.file("ref.tum")));
    EXPECT_TRUE(exitedWith(r, 0)) << r.describe();
    return readBytes(tmp.file("ref.tum"));
  }();
  return bytes;
}

/// A character device like /dev/null (1, 3) made in `dir`; empty if this process may not
/// make one (no CAP_MKNOD).
fs::path makeNullDevice(const fs::path& dir) {
  const fs::path dev = dir / "null-device";
  if (mknod(dev.c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0) return {};
  return dev;
}

// ---------------------------------------------------------------------------------------
// D1: devices, FIFOs and symlinks as outputs
// ---------------------------------------------------------------------------------------

TEST(OutputSafety, LocalizeRefusesACharacterDeviceAsOutput) {
  ScratchDir tmp;
  const fs::path dev = makeNullDevice(tmp.path());
  if (dev.empty()) GTEST_SKIP() << "cannot mknod here (no CAP_MKNOD)";
  const ProcessResult r = bioloc(localizeArgs(shortCase(), dev, /*quiet=*/false));
  EXPECT_TRUE(exitedWith(r, 2)) << r.describe();
  EXPECT_TRUE(isCharacterDevice(dev)) << "the device was replaced";
  EXPECT_FALSE(ranLocalization(r)) << "refused only after the run:\n" << r.output;
  EXPECT_TRUE(hasErrorLineNaming(r, str(dev)));
  EXPECT_EQ(entryNames(tmp.path()), std::set<std::string>{"null-device"});
}

TEST(OutputSafety, LocalizeRefusesDevNullAsOutput) {
  ASSERT_TRUE(isCharacterDevice("/dev/null"));
  {
    // The same kind of file in scratch first: if bioloc replaces that one, it would
    // replace the machine's /dev/null too.
    ScratchDir tmp;
    const fs::path dev = makeNullDevice(tmp.path());
    if (!dev.empty()) {
      const ProcessResult r = bioloc(localizeArgs(shortCase(), dev));
      ASSERT_TRUE(isCharacterDevice(dev))
          << "bioloc replaced a character device in scratch; not trying /dev/null. "
          << r.describe();
    }
  }
  SystemPathGuard guard = SystemPathGuard::device("/dev/null", 1, 3);
  const ProcessResult r = bioloc(localizeArgs(shortCase(), "/dev/null", /*quiet=*/false));
  const bool still_device = isCharacterDevice("/dev/null");
  EXPECT_FALSE(guard.restore()) << "bioloc replaced /dev/null (put back by the test)";
  EXPECT_TRUE(still_device);
  EXPECT_TRUE(exitedWith(r, 2)) << r.describe();
  EXPECT_FALSE(ranLocalization(r)) << "refused only after the run:\n" << r.output;
  EXPECT_TRUE(hasErrorLineNaming(r, "/dev/null"));
  EXPECT_FALSE(fs::exists("/dev/null.tmp"));
}

TEST(OutputSafety, LocalizeRefusesAFifoAsOutput) {
  ScratchDir tmp;
  const fs::path fifo = tmp.file("est.tum");
  ASSERT_EQ(mkfifo(fifo.c_str(), 0644), 0);
  ProcessOptions o;
  o.timeout = std::chrono::seconds(60);  // opening a FIFO without a reader blocks
  const ProcessResult r = bioloc(localizeArgs(shortCase(), fifo, /*quiet=*/false), o);
  EXPECT_FALSE(r.timed_out) << "bioloc blocked on the FIFO";
  EXPECT_TRUE(exitedWith(r, 2)) << r.describe();
  EXPECT_EQ(entryState(fifo).value_or(EntryState{}).type, 'p') << "the FIFO was replaced";
  EXPECT_FALSE(ranLocalization(r)) << r.output;
  EXPECT_TRUE(hasErrorLineNaming(r, str(fifo)));
  EXPECT_EQ(entryNames(tmp.path()), std::set<std::string>{"est.tum"});
}

TEST(OutputSafety, LocalizeRefusesDevStdoutAsOutput) {
  std::error_code ec;
  const fs::path stdout_target = fs::read_symlink("/dev/stdout", ec);
  if (ec) GTEST_SKIP() << "/dev/stdout is not a symlink here";
  {
    // A symlink like /dev/stdout in scratch first.
    ScratchDir tmp;
    const fs::path link = tmp.file("stdout");
    fs::create_symlink(stdout_target, link);
    const ProcessResult r = bioloc(localizeArgs(shortCase(), link));
    ASSERT_TRUE(isSymlinkTo(link, stdout_target))
        << "bioloc replaced a symlink to " << stdout_target
        << " in scratch; not trying /dev/stdout. " << r.describe();
    EXPECT_TRUE(exitedWith(r, 2)) << r.describe();
  }
  SystemPathGuard guard = SystemPathGuard::symlink("/dev/stdout", stdout_target);
  const ProcessResult r = bioloc(localizeArgs(shortCase(), "/dev/stdout", /*quiet=*/false));
  const bool still_link = isSymlinkTo("/dev/stdout", stdout_target);
  EXPECT_FALSE(guard.restore()) << "bioloc replaced /dev/stdout (put back by the test)";
  EXPECT_TRUE(still_link);
  EXPECT_TRUE(exitedWith(r, 2)) << r.describe();
  EXPECT_FALSE(ranLocalization(r)) << r.output;
  EXPECT_TRUE(hasErrorLineNaming(r, "/dev/stdout"));
}

TEST(OutputSafety, LocalizeWritesThroughASymlinkToARegularFile) {
  ScratchDir tmp;
  fs::create_directories(tmp.file("real"));
  fs::create_directories(tmp.file("out"));
  const fs::path target = tmp.file("real") / "target.tum";
  writeBytes(target, "old\n");
  const fs::path link = tmp.file("out") / "est.tum";
  fs::create_symlink(target, link);
  const ProcessResult r = bioloc(localizeArgs(shortCase(), link));
  ASSERT_TRUE(exitedWith(r, 0)) << r.describe();
  EXPECT_TRUE(isSymlinkTo(link, target)) << "the symlink was replaced";
  EXPECT_TRUE(sameBytes(readBytes(target), referenceEstimate()))
      << "the target did not get the estimate";
  // No temp file left in either directory.
  EXPECT_EQ(entryNames(tmp.file("real")), std::set<std::string>{"target.tum"});
  EXPECT_EQ(entryNames(tmp.file("out")), std::set<std::string>{"est.tum"});
}

TEST(OutputSafety, LocalizeRefusesASymlinkToDevFull) {
  ASSERT_TRUE(isCharacterDevice("/dev/full"));
  ScratchDir tmp;
  const fs::path link = tmp.file("est.tum");
  fs::create_symlink("/dev/full", link);
  const ProcessResult r = bioloc(localizeArgs(shortCase(), link, /*quiet=*/false));
  EXPECT_TRUE(exitedWith(r, 2)) << r.describe();
  EXPECT_TRUE(isSymlinkTo(link, "/dev/full")) << "the symlink was replaced";
  EXPECT_TRUE(isCharacterDevice("/dev/full"));
  EXPECT_FALSE(ranLocalization(r)) << r.output;
  EXPECT_TRUE(hasErrorLineNamingAny(r, {str(link), "/dev/full"}));
  EXPECT_EQ(entryNames(tmp.path()), std::set<std::string>{"est.tum"});
}

// ---------------------------------------------------------------------------------------
// D2: an output that is one of the command's inputs
// ---------------------------------------------------------------------------------------

TEST(OutputSafety, LocalizeRefusesEachInputAsOutputDirectlyOrThroughALink) {
  for (const char* input : {"run.log", "map.yaml", "map.pgm"}) {
    for (const char* alias : {"same path", "hard link", "symlink"}) {
      SCOPED_TRACE(std::string(input) + " via " + alias);
      ScratchDir tmp;
      const fs::path c = tmp.file("case");
      copyShortCase(c);
      fs::create_directories(tmp.file("out"));
      fs::path output = c / input;
      if (std::string(alias) == "hard link") {
        output = tmp.file("out") / "est.tum";
        fs::create_hard_link(c / input, output);
      } else if (std::string(alias) == "symlink") {
        output = tmp.file("out") / "est.tum";
        fs::create_symlink(c / input, output);
      }
      const TreeSnapshot before = snapshotTree(tmp.path());
      const ProcessResult r = bioloc(localizeArgs(c, output, /*quiet=*/false));
      EXPECT_TRUE(exitedWith(r, 2)) << r.describe();
      EXPECT_EQ(treeChanges(before, snapshotTree(tmp.path())), "");
      EXPECT_FALSE(ranLocalization(r)) << "refused only after the run:\n" << r.output;
      EXPECT_TRUE(hasErrorLineNamingAny(r, {str(output), input}));
    }
  }
}

TEST(OutputSafety, LocalizeRefusesACaseFileAsOutput) {
  for (const char* input : {"run.log", "map.yaml", "meta.json", "landmarks.txt"}) {
    SCOPED_TRACE(input);
    ScratchDir tmp;
    const fs::path c = tmp.file("case");
    copyShortCase(c);
    const TreeSnapshot before = snapshotTree(tmp.path());
    const ProcessResult r = bioloc({"localize", "--case", str(c), "--method", "posecell",
                                    "--output", str(c / input), "--quiet"});
    EXPECT_TRUE(exitedWith(r, 2)) << r.describe();
    EXPECT_EQ(treeChanges(before, snapshotTree(tmp.path())), "");
    EXPECT_TRUE(hasErrorLineNaming(r, input));
  }
}

TEST(OutputSafety, LocalizeRefusesTheLogAsEventsOrSummary) {
  for (const char* flag : {"--events", "--summary-json"}) {
    SCOPED_TRACE(flag);
    ScratchDir tmp;
    const fs::path c = tmp.file("case");
    copyShortCase(c);
    const TreeSnapshot before = snapshotTree(tmp.path());
    Args args = localizeArgs(c, tmp.file("est.tum"));
    args.insert(args.end(), {"--landmarks", str(c / "landmarks.txt"), flag, str(c / "run.log")});
    const ProcessResult r = bioloc(args);
    EXPECT_TRUE(exitedWith(r, 2)) << r.describe();
    // Refused before the run: not even the estimate is written.
    EXPECT_EQ(treeChanges(before, snapshotTree(tmp.path())), "");
    EXPECT_TRUE(hasErrorLineNaming(r, "run.log"));
  }
}

TEST(OutputSafety, EvaluateRefusesItsInputsAsJson) {
  for (const char* input : {"est.tum", "groundtruth.tum", "meta.json"}) {
    SCOPED_TRACE(input);
    ScratchDir tmp;
    writeBytes(tmp.file("est.tum"), referenceEstimate());
    copyFile(shortCase() / "groundtruth.tum", tmp.file("groundtruth.tum"));
    copyFile(shortCase() / "meta.json", tmp.file("meta.json"));
    const TreeSnapshot before = snapshotTree(tmp.path());
    const ProcessResult r = bioloc({"evaluate", "--estimate", tmp.file("est.tum"), "--groundtruth",
                                    tmp.file("groundtruth.tum"), "--meta", tmp.file("meta.json"),
                                    "--json", tmp.file(input)});
    EXPECT_TRUE(exitedWith(r, 2)) << r.describe();
    EXPECT_EQ(treeChanges(before, snapshotTree(tmp.path())), "");
    EXPECT_FALSE(contains(r.output, "whole run")) << "refused only after the work:\n" << r.output;
    EXPECT_TRUE(hasErrorLineNaming(r, input));
  }
}

TEST(OutputSafety, ProjectScanRefusesItsCloudAsOutputOrPoints) {
  for (const char* flag : {"--output", "--points"}) {
    SCOPED_TRACE(flag);
    ScratchDir tmp;
    writeBytes(tmp.file("cloud.dat"), smallCloudText());
    const TreeSnapshot before = snapshotTree(tmp.path());
    Args args{
        "project-scan", tmp.file("cloud.dat"), "--z-min", "0.2", "--z-max", "1.5", "--beams", "90"};
    if (std::string(flag) == "--output") {
      args.insert(args.end(), {"--output", tmp.file("cloud.dat")});
    } else {
      args.insert(args.end(),
                  {"--output", tmp.file("scan.csv"), "--points", tmp.file("cloud.dat")});
    }
    const ProcessResult r = bioloc(args);
    EXPECT_TRUE(exitedWith(r, 2)) << r.describe();
    EXPECT_EQ(treeChanges(before, snapshotTree(tmp.path())), "");
    EXPECT_TRUE(hasErrorLineNaming(r, "cloud.dat"));
  }
}

TEST(OutputSafety, ConvertRadishRefusesAnOutputDirectoryHoldingItsLog) {
  ScratchDir tmp;
  const fs::path dir = tmp.file("case");
  fs::create_directories(dir);
  writeBytes(dir / "run.log", radishLogHead(1000));
  const TreeSnapshot before = snapshotTree(tmp.path());
  const ProcessResult r =
      bioloc({"convert", "radish", str(dir / "run.log"), "--output", str(dir), "--force"});
  EXPECT_TRUE(exitedWith(r, 2)) << r.describe();
  EXPECT_EQ(treeChanges(before, snapshotTree(tmp.path())), "");
  EXPECT_TRUE(hasErrorLineNaming(r, "run.log"));
}

TEST(OutputSafety, MapKeepsItsLogThatLiesInTheOutputDirectory) {
  ScratchDir tmp;
  const fs::path dir = tmp.file("m");
  copyFile(shortCase() / "run.log", dir / "run.log");
  const std::string log = readBytes(dir / "run.log");
  const ProcessResult r =
      bioloc({"map", "--log", str(dir / "run.log"), "--poses", "truepos", "--output", str(dir)});
  EXPECT_TRUE(exitedWith(r, 0)) << r.describe();
  EXPECT_TRUE(sameBytes(readBytes(dir / "run.log"), log));
  EXPECT_EQ(entryNames(dir),
            (std::set<std::string>{"landmarks.txt", "map.pgm", "map.yaml", "run.log"}));
  EXPECT_EQ(hiddenEntries(tmp.path()), std::set<std::string>{});
}

TEST(OutputSafety, MapRefusesALogNamedLikeOneOfItsOutputs) {
  for (const char* name : {"landmarks.txt", "map.yaml"}) {
    SCOPED_TRACE(name);
    ScratchDir tmp;
    const fs::path dir = tmp.file("m");
    copyFile(shortCase() / "run.log", dir / name);
    const TreeSnapshot before = snapshotTree(tmp.path());
    const ProcessResult r =
        bioloc({"map", "--log", str(dir / name), "--poses", "truepos", "--output", str(dir)});
    EXPECT_TRUE(exitedWith(r, 2)) << r.describe();
    EXPECT_EQ(treeChanges(before, snapshotTree(tmp.path())), "");
    EXPECT_TRUE(hasErrorLineNaming(r, name));
  }
}

// ---------------------------------------------------------------------------------------
// D11 (without a signal): a user's file named like a temp file
// ---------------------------------------------------------------------------------------

TEST(OutputSafety, LocalizeLeavesTheUsersTmpFileAlone) {
  for (const bool old_estimate : {false, true}) {
    SCOPED_TRACE(old_estimate ? "est.tum exists" : "no est.tum");
    ScratchDir tmp;
    const std::string mine = "my own notes, not bioloc's\n";
    writeBytes(tmp.file("est.tum.tmp"), mine);
    if (old_estimate) writeBytes(tmp.file("est.tum"), "old\n");
    const ProcessResult r = bioloc(localizeArgs(shortCase(), tmp.file("est.tum")));
    ASSERT_TRUE(exitedWith(r, 0)) << r.describe();
    EXPECT_TRUE(sameBytes(readBytes(tmp.file("est.tum.tmp")), mine));
    EXPECT_TRUE(sameBytes(readBytes(tmp.file("est.tum")), referenceEstimate()));
    EXPECT_EQ(entryNames(tmp.path()), (std::set<std::string>{"est.tum", "est.tum.tmp"}));
  }
}

// ---------------------------------------------------------------------------------------
// D15: outputs of an earlier run that this run does not write
// ---------------------------------------------------------------------------------------

/// Whether `name` is one of the files `compare` writes for run `run` (1-based) or for all.
bool isCompareOutputOfRun(const std::string& name, int run) {
  const std::string k = "-run" + std::to_string(run);
  for (const char* m : {"posecell", "mcl"}) {
    for (const char* suffix : {".tum", "-errors.csv", "-events.csv", "-status.csv"}) {
      if (name == std::string(m) + k + suffix) return true;
    }
  }
  return name == "results.json" || name == "results.csv" ||
         (name.size() > 4 && name.substr(name.size() - 4) == ".png");
}

TEST(OutputSafety, CompareWithFewerRunsLeavesOnlyTheNewRunsFiles) {
  ScratchDir tmp;
  const fs::path c = tmp.file("case");
  copyShortCase(c);
  const fs::path out = tmp.file("out");
  fs::create_directories(out / "mine");
  const std::string notes = "the user's notes\n";
  writeBytes(out / "notes.txt", notes);
  writeBytes(out / "mine" / "keep.txt", notes);
  const auto compare = [&](const char* runs) {
    return bioloc({"compare", "--case", str(c), "--methods", "posecell,mcl", "--runs", runs,
                   "--no-plots", "--quiet", "--threads", "1", "--output", str(out)});
  };
  const ProcessResult three = compare("3");
  ASSERT_TRUE(exitedWith(three, 0)) << three.describe();
  ASSERT_TRUE(fs::exists(out / "mcl-run3.tum"));
  const ProcessResult one = compare("1");
  ASSERT_TRUE(exitedWith(one, 0)) << one.describe();
  for (const std::string& name : entryNames(out)) {
    if (name == "notes.txt" || name == "mine") continue;
    EXPECT_TRUE(isCompareOutputOfRun(name, 1)) << "left over: " << name;
  }
  for (const char* name : {"results.json", "results.csv", "mcl-run1.tum", "posecell-run1.tum",
                           "mcl-run1-errors.csv", "posecell-run1-errors.csv"}) {
    EXPECT_TRUE(fs::exists(out / name)) << name;
  }
  EXPECT_TRUE(sameBytes(readBytes(out / "notes.txt"), notes));
  EXPECT_TRUE(sameBytes(readBytes(out / "mine" / "keep.txt"), notes));
  EXPECT_EQ(hiddenEntries(out), std::set<std::string>{});
  EXPECT_EQ(hiddenEntries(tmp.path()), std::set<std::string>{});
}

TEST(OutputSafety, SimulateForceDropsTheOldLandmarksAndKeepsTheUsersFiles) {
  ScratchDir tmp;
  const fs::path out = tmp.file("case");
  const ProcessResult first = bioloc(shortCaseSimulateArgs(out));
  ASSERT_TRUE(exitedWith(first, 0)) << first.describe();
  copyFile(shortCase() / "landmarks.txt", out / "landmarks.txt");
  const std::string notes = "the user's notes\n";
  writeBytes(out / "notes.txt", notes);
  Args again = shortCaseSimulateArgs(out);
  again[6] = "2";  // --seed 2: another maze, so the old view cells do not fit it
  again.push_back("--force");
  const ProcessResult second = bioloc(again);
  ASSERT_TRUE(exitedWith(second, 0)) << second.describe();
  EXPECT_FALSE(fs::exists(out / "landmarks.txt")) << "stale view cells of another maze";
  EXPECT_TRUE(sameBytes(readBytes(out / "notes.txt"), notes));
  EXPECT_EQ(entryNames(out), (std::set<std::string>{"groundtruth.tum", "map.pgm", "map.yaml",
                                                    "meta.json", "notes.txt", "run.log"}));
  EXPECT_EQ(hiddenEntries(tmp.path()), std::set<std::string>{});
}

// ---------------------------------------------------------------------------------------
// D6: a write that fails
// ---------------------------------------------------------------------------------------

constexpr rlim_t kTinyFileLimit = 300;  // bytes; every output here is larger

TEST(OutputSafety, EvaluateReportsAJsonWriteThatFails) {
  for (const bool old_file : {true, false}) {
    SCOPED_TRACE(old_file ? "over an old result.json" : "a new result.json");
    ScratchDir tmp;
    writeBytes(tmp.file("est.tum"), referenceEstimate());
    fs::create_directories(tmp.file("out"));
    const fs::path json = tmp.file("out") / "result.json";
    if (old_file) writeBytes(json, "old\n");
    ProcessOptions o;
    o.file_size_limit = kTinyFileLimit;
    const ProcessResult r = bioloc({"evaluate", "--estimate", tmp.file("est.tum"), "--groundtruth",
                                    str(shortCase() / "groundtruth.tum"), "--json", str(json)},
                                   o);
    EXPECT_TRUE(exitedWith(r, 1)) << r.describe();
    EXPECT_TRUE(hasErrorLineNaming(r, str(json) + ":"));  // the file, not a temp file
    if (old_file) {
      EXPECT_TRUE(sameBytes(readBytes(json), "old\n"));
      EXPECT_EQ(entryNames(tmp.file("out")), std::set<std::string>{"result.json"});
    } else {
      EXPECT_EQ(entryNames(tmp.file("out")), std::set<std::string>{});
    }
  }
}

TEST(OutputSafety, CompareReportsAWriteThatFails) {
  ScratchDir tmp;
  const fs::path c = tmp.file("case");
  copyShortCase(c);
  const fs::path out = tmp.file("out");
  fs::create_directories(out);
  writeBytes(out / "results.csv", "old\n");
  writeBytes(out / "notes.txt", "notes\n");
  const TreeSnapshot before = snapshotTree(tmp.path());
  ProcessOptions o;
  o.file_size_limit = kTinyFileLimit;
  const ProcessResult r = bioloc({"compare", "--case", str(c), "--methods", "mcl,posecell",
                                  "--runs", "1", "--no-plots", "--quiet", "--output", str(out)},
                                 o);
  EXPECT_TRUE(exitedWith(r, 1)) << r.describe();
  // The error names the file that failed as the user knows it, `out/NAME: ...`, not a temp
  // file or a staging directory of bioloc's.
  std::vector<std::string> names;
  for (const char* m : {"mcl", "posecell"}) {
    for (const char* suffix :
         {"-run1.tum", "-run1-errors.csv", "-run1-events.csv", "-run1-status.csv"}) {
      names.push_back(str(out / (std::string(m) + suffix)) + ":");
    }
  }
  names.push_back(str(out / "results.csv") + ":");
  names.push_back(str(out / "results.json") + ":");
  EXPECT_TRUE(hasErrorLineNamingAny(r, names));
  // The old results stay as they were; nothing half-written is left.
  EXPECT_EQ(treeChanges(before, snapshotTree(tmp.path())), "");
}

TEST(OutputSafety, EvaluateRefusesASymlinkToDevFullAsJson) {
  ScratchDir tmp;
  writeBytes(tmp.file("est.tum"), referenceEstimate());
  const fs::path link = tmp.file("result.json");
  fs::create_symlink("/dev/full", link);
  const ProcessResult r = bioloc({"evaluate", "--estimate", tmp.file("est.tum"), "--groundtruth",
                                  str(shortCase() / "groundtruth.tum"), "--json", str(link)});
  EXPECT_TRUE(exitedWith(r, 2)) << r.describe();
  EXPECT_TRUE(isSymlinkTo(link, "/dev/full"));
  EXPECT_TRUE(hasErrorLineNamingAny(r, {str(link), "/dev/full"}));
}

// ---------------------------------------------------------------------------------------
// D5: an output name with shell syntax in it
// ---------------------------------------------------------------------------------------

TEST(OutputSafety, CompareTakesAnOutputWithShellCharactersLiterally) {
  ScratchDir tmp;
  copyShortCase(tmp.file("case"));
  const std::string name = "x_$(touch pwned)";
  ProcessOptions o;
  o.cwd = tmp.path();
  // Plots on: the plotting step is where a shell could see the name.
  const ProcessResult r = bioloc(
      {"compare", "--case", "case", "--methods", "mcl", "--runs", "1", "--quiet", "--output", name},
      o);
  EXPECT_TRUE(exitedWith(r, 0)) << r.describe();
  EXPECT_FALSE(fs::exists(tmp.file("pwned"))) << "a shell ran the output name";
  EXPECT_TRUE(fs::is_directory(tmp.file(name)));
  EXPECT_TRUE(fs::exists(tmp.file(name) / "results.json"));
  EXPECT_EQ(entryNames(tmp.path()), (std::set<std::string>{"case", name}));
  EXPECT_FALSE(contains(r.output, "Traceback")) << r.output;
}

// ---------------------------------------------------------------------------------------
// D10: an output in a directory that does not exist
// ---------------------------------------------------------------------------------------

/// The missing directories to try: one in scratch, and /nonexistent as the brief names it
/// (only when it does not exist; a faulty bioloc that creates it has it removed again).
class MissingDirectories {
 public:
  MissingDirectories() {
    dirs_.push_back(scratch_.file("nonexistent"));
    std::error_code ec;
    if (!fs::exists(fs::symlink_status("/nonexistent", ec))) dirs_.emplace_back("/nonexistent");
  }
  ~MissingDirectories() {
    std::error_code ec;
    if (dirs_.size() > 1) fs::remove_all("/nonexistent", ec);
  }
  MissingDirectories(const MissingDirectories&) = delete;
  MissingDirectories& operator=(const MissingDirectories&) = delete;
  [[nodiscard]] const std::vector<fs::path>& dirs() const { return dirs_; }

 private:
  ScratchDir scratch_;
  std::vector<fs::path> dirs_;
};

TEST(OutputSafety, LocalizeRefusesAMissingOutputDirectoryBeforeTheRun) {
  const MissingDirectories missing_dirs;
  for (const fs::path& missing : missing_dirs.dirs()) {
    SCOPED_TRACE(str(missing));
    const ProcessResult r =
        bioloc(localizeArgs(shortCase(), missing / "dir" / "est.tum", /*quiet=*/false));
    EXPECT_TRUE(exitedWith(r, 2)) << r.describe();
    EXPECT_FALSE(ranLocalization(r)) << "progress printed before the error:\n" << r.output;
    EXPECT_TRUE(isOneLineErrorNaming(r, str(missing / "dir")));
    EXPECT_FALSE(fs::exists(missing)) << "bioloc created the missing directory";
  }
}

TEST(OutputSafety, EvaluateRefusesAMissingJsonDirectoryBeforeTheWork) {
  ScratchDir tmp;
  writeBytes(tmp.file("est.tum"), referenceEstimate());
  const MissingDirectories missing_dirs;
  for (const fs::path& missing : missing_dirs.dirs()) {
    SCOPED_TRACE(str(missing));
    const ProcessResult r =
        bioloc({"evaluate", "--estimate", tmp.file("est.tum"), "--groundtruth",
                str(shortCase() / "groundtruth.tum"), "--json", str(missing / "x.json")});
    EXPECT_TRUE(exitedWith(r, 2)) << r.describe();
    // One line: the error, and no table of results before it.
    EXPECT_TRUE(isOneLineErrorNaming(r, str(missing)));
    EXPECT_FALSE(fs::exists(missing)) << "bioloc created the missing directory";
  }
}

TEST(OutputSafety, ProjectScanRefusesAMissingOutputDirectoryBeforeTheWork) {
  const MissingDirectories missing_dirs;
  for (const fs::path& missing : missing_dirs.dirs()) {
    for (const char* flag : {"--output", "--points"}) {
      SCOPED_TRACE(str(missing) + " " + flag);
      ScratchDir tmp;
      writeBytes(tmp.file("cloud.dat"), smallCloudText());
      Args args{"project-scan", tmp.file("cloud.dat"), "--z-min", "0.2", "--z-max", "1.5"};
      if (std::string(flag) == "--output") {
        args.insert(args.end(), {"--output", str(missing / "x.csv")});
      } else {
        args.insert(args.end(),
                    {"--output", tmp.file("scan.csv"), "--points", str(missing / "p.csv")});
      }
      const ProcessResult r = bioloc(args);
      EXPECT_TRUE(exitedWith(r, 2)) << r.describe();
      EXPECT_TRUE(isOneLineErrorNaming(r, str(missing)));
      EXPECT_EQ(entryNames(tmp.path()), std::set<std::string>{"cloud.dat"});
      EXPECT_FALSE(fs::exists(missing)) << "bioloc created the missing directory";
    }
  }
}

// ---------------------------------------------------------------------------------------
// D7, usage errors, seeds
// ---------------------------------------------------------------------------------------

TEST(OutputSafety, EvaluateRejectsNanOptionsWithOneLine) {
  for (const char* option : {"--tolerance", "--threshold", "--hold"}) {
    SCOPED_TRACE(option);
    ScratchDir tmp;
    writeBytes(tmp.file("est.tum"), referenceEstimate());
    const ProcessResult r =
        bioloc({"evaluate", "--estimate", tmp.file("est.tum"), "--groundtruth",
                str(shortCase() / "groundtruth.tum"), option, "nan", "--json", tmp.file("r.json")});
    EXPECT_TRUE(exitedWith(r, 2)) << r.describe();
    EXPECT_TRUE(isOneLineErrorNaming(r, std::string(option).substr(2)));
    EXPECT_FALSE(fs::exists(tmp.file("r.json")));
  }
}

TEST(OutputSafety, RangeErrorsPrintShortNumbers) {
  ScratchDir tmp;
  writeBytes(tmp.file("est.tum"), referenceEstimate());
  const std::string gt = str(shortCase() / "groundtruth.tum");
  const Args localize{"localize", "--case",  str(shortCase()), "--threads",
                      "-1",       "--quiet", "--output",       tmp.file("e.tum")};
  const std::vector<Args> cases = {
      localize,
      {"evaluate", "--estimate", tmp.file("est.tum"), "--groundtruth", gt, "--threshold", "-1"},
      {"evaluate", "--estimate", tmp.file("est.tum"), "--groundtruth", gt, "--tolerance", "-1"},
      {"evaluate", "--estimate", tmp.file("est.tum"), "--groundtruth", gt, "--hold", "-1"},
      {"compare", "--case", str(shortCase()), "--threads", "0", "--output", tmp.file("c")},
      {"map", "--log", str(shortCase() / "run.log"), "--resolution", "-1", "--output",
       tmp.file("m")},
  };
  for (const Args& args : cases) {
    SCOPED_TRACE(args[0] + " " + args[args.size() - 2] + " " + args.back());
    const ProcessResult r = bioloc(args);
    EXPECT_TRUE(exitedWith(r, 2)) << r.describe();
    for (const std::string& line : nonEmptyLines(r.output)) {
      EXPECT_LE(line.size(), 200u) << line;
    }
  }
  EXPECT_EQ(entryNames(tmp.path()), std::set<std::string>{"est.tum"});
}

TEST(OutputSafety, UsageErrorsExitWithTwo) {
  ScratchDir tmp;
  const std::string c = str(shortCase());
  const std::vector<Args> cases = {
      {},              // no command
      {"frobnicate"},  // unknown command
      {"localize", "--case", c, "--output", tmp.file("e.tum"), "--no-such-option"},
      {"localize", "--case", c, "--method", "ekf", "--output", tmp.file("e.tum")},
      {"evaluate", "--estimate", str(shortCase() / "groundtruth.tum")},  // no --groundtruth
      {"compare", "--case", c},                                          // no --output
      {"compare", "--case", c, "--output", tmp.file("c"), "--runs", "two"},
      {"map", "--log", str(shortCase() / "run.log")},  // no --output
      {"simulate", "--world", "maze"},                 // no --output
      {"simulate", "--world", "atlantis", "--output", tmp.file("s")},
      {"convert", "radish", "--output", tmp.file("r")},  // no log
      {"convert"},                                       // no converter
      {"project-scan", "--output", tmp.file("x.csv")},   // no input, no band
      {"info"},                                          // nothing to describe
  };
  for (const Args& args : cases) {
    std::string line;
    for (const std::string& a : args) line += a + " ";
    SCOPED_TRACE(line);
    const ProcessResult r = bioloc(args);
    EXPECT_TRUE(exitedWith(r, 2)) << r.describe();
  }
  EXPECT_EQ(entryNames(tmp.path()), std::set<std::string>{});
  const ProcessResult help = bioloc({"localize", "--help"});
  EXPECT_TRUE(exitedWith(help, 0)) << help.describe();
}

TEST(OutputSafety, SeedAboveTwoToTheSixtyFourMinusOneIsRejected) {
  const std::string too_big = "18446744073709551616";  // 2^64
  for (const char* seed : {too_big.c_str(), "-1"}) {
    SCOPED_TRACE(seed);
    ScratchDir tmp;
    const ProcessResult loc = bioloc({"localize", "--case", str(shortCase()), "--method", "mcl",
                                      "--seed", seed, "--quiet", "--output", tmp.file("e.tum")});
    EXPECT_TRUE(exitedWith(loc, 2)) << loc.describe();
    const ProcessResult cmp =
        bioloc({"compare", "--case", str(shortCase()), "--methods", "mcl", "--seed", seed,
                "--no-plots", "--quiet", "--output", tmp.file("c")});
    EXPECT_TRUE(exitedWith(cmp, 2)) << cmp.describe();
    EXPECT_EQ(entryNames(tmp.path()), std::set<std::string>{});
  }
  // The largest seed is accepted.
  ScratchDir tmp;
  const ProcessResult max =
      bioloc({"localize", "--case", str(shortCase()), "--method", "mcl", "--seed",
              "18446744073709551615", "--quiet", "--output", tmp.file("e.tum")});
  EXPECT_TRUE(exitedWith(max, 0)) << max.describe();
}

}  // namespace
}  // namespace bioloc::test
