// End to end: bioloc killed (SIGKILL) or interrupted (SIGTERM) while it writes.
//
// Each test first times one complete run, then signals further runs at delays spread over
// that time (a few iterations), and after each one asserts what must hold whenever the
// signal came: before the run wrote anything, while it wrote, or after it finished. A
// reader sees the old outputs or the complete new ones, never a mix or a truncated file;
// the user's own files are never touched; after SIGTERM no temp file or staging directory
// is left, and the process ends by that signal (or exits 0 if it had finished).
#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_process.hpp"

namespace bioloc::test {
namespace {

using Args = std::vector<std::string>;

std::string str(const fs::path& p) { return p.string(); }

/// When a signal goes: at a fraction of a complete run's wall time, or `after` ms after
/// the output first shows `after_output` (the end of a progress line, just before the
/// writes).
struct SignalPoint {
  double fraction = 0.0;
  std::string after_output;
  int after_ms = 0;

  [[nodiscard]] std::string describe(std::chrono::milliseconds full_run) const {
    if (!after_output.empty()) {
      return std::to_string(after_ms) + " ms after the progress line ended";
    }
    return "after " + std::to_string(fraction * 100.0).substr(0, 5) + "% of a " +
           std::to_string(full_run.count()) + " ms run";
  }
};

SignalPoint at(double fraction) {
  SignalPoint p;
  p.fraction = fraction;
  return p;
}

SignalPoint afterProgressLine(int ms) {
  SignalPoint p;
  p.after_output = "\n";
  p.after_ms = ms;
  return p;
}

/// From the start (before bioloc has set anything up) to the end, where the writes are.
const std::vector<SignalPoint> kTimedPoints = {at(0.1), at(0.5),  at(0.8),
                                               at(0.9), at(0.95), at(1.0)};
/// For commands with a progress line: a few over the run, then at the writes.
const std::vector<SignalPoint> kProgressPoints = {
    at(0.1), at(0.6), at(0.9), at(1.0), afterProgressLine(0), afterProgressLine(3)};

ProcessOptions signalAt(int sig, const SignalPoint& point, std::chrono::milliseconds full_run) {
  ProcessOptions o;
  o.signal = sig;
  o.timeout = std::chrono::minutes(2);
  if (point.after_output.empty()) {
    o.signal_delay = std::chrono::milliseconds(
        static_cast<long long>(point.fraction * static_cast<double>(full_run.count())));
  } else {
    o.signal_after_output = point.after_output;
    o.signal_delay = std::chrono::milliseconds(point.after_ms);
  }
  return o;
}

/// It finished (exit 0) before the signal, or the signal ended it.
::testing::AssertionResult finishedOrEndedBy(const ProcessResult& r, int sig) {
  if (r.exited && r.exit_code == 0) return ::testing::AssertionSuccess();
  if (r.signaled && r.term_signal == sig) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "expected exit 0 or death by signal " << sig << "; " << r.describe();
}

/// A map directory's pair of files.
struct MapPair {
  std::string yaml, pgm;
  bool operator==(const MapPair& o) const { return yaml == o.yaml && pgm == o.pgm; }
};

MapPair readMapPair(const fs::path& dir) {
  return {readBytes(dir / "map.yaml"), readBytes(dir / "map.pgm")};
}

Args octomapArgs(const fs::path& output, const char* resolution) {
  Args a{"map",     "--octomap", str(bundled("octomap/geb079.bt")),
         "--z-min", "0.2",       "--z-max",
         "1.5",     "--output",  str(output)};
  if (resolution != nullptr) a.insert(a.end(), {"--resolution", resolution});
  return a;
}

/// D3: `map --octomap ... --resolution 0.01` over a directory holding a coarser map, killed
/// by `sig` at delays over the run.
void checkMapInterrupted(int sig) {
  ScratchDir tmp;
  const fs::path parent = tmp.file("maps");
  const fs::path dir = parent / "m";
  fs::create_directories(parent);

  // The new pair, from a complete run elsewhere (the same arguments give the same bytes).
  const ProcessResult ref = bioloc(octomapArgs(tmp.file("ref"), "0.01"));
  ASSERT_TRUE(ref.exited && ref.exit_code == 0) << ref.describe();
  const MapPair fine = readMapPair(tmp.file("ref"));
  const std::chrono::milliseconds full_run = ref.wall;

  const std::string notes = "the user's notes\n";
  const auto writeOldMap = [&] {
    const ProcessResult old = bioloc(octomapArgs(dir, nullptr));  // the tree's 0.08 m
    ASSERT_TRUE(old.exited && old.exit_code == 0) << old.describe();
    writeBytes(dir / "notes.txt", notes);
  };
  writeOldMap();
  if (::testing::Test::HasFatalFailure()) return;
  const MapPair coarse = readMapPair(dir);
  ASSERT_NE(coarse.pgm, fine.pgm);
  ASSERT_NE(coarse.yaml, fine.yaml);

  for (const SignalPoint& point : kTimedPoints) {
    SCOPED_TRACE("signal " + std::to_string(sig) + " " + point.describe(full_run));
    const ProcessResult r = bioloc(octomapArgs(dir, "0.01"), signalAt(sig, point, full_run));
    EXPECT_TRUE(finishedOrEndedBy(r, sig));

    // The old pair or the new pair, as a whole, and it loads.
    ASSERT_TRUE(fs::is_directory(dir)) << "the map directory is gone";
    const MapPair now = readMapPair(dir);
    const bool is_old = now == coarse, is_new = now == fine;
    EXPECT_TRUE(is_old || is_new) << "a mixed or truncated map: map.yaml "
                                  << (now.yaml == coarse.yaml ? "old"
                                      : now.yaml == fine.yaml ? "new"
                                                              : "neither")
                                  << ", map.pgm "
                                  << (now.pgm == coarse.pgm ? "old"
                                      : now.pgm == fine.pgm ? "new"
                                                            : "neither")
                                  << " (" << now.pgm.size() << " bytes)";
    const ProcessResult info = bioloc({"info", str(dir / "map.yaml")});
    EXPECT_TRUE(info.exited && info.exit_code == 0) << info.describe();
    EXPECT_TRUE(sameBytes(readBytes(dir / "notes.txt"), notes));

    // Nothing but the map and the user's file in the directory, apart from hidden entries
    // a SIGKILL may leave; after SIGTERM none, neither inside nor beside it.
    for (const std::string& name : entryNames(dir)) {
      const bool expected = name == "map.yaml" || name == "map.pgm" || name == "notes.txt";
      EXPECT_TRUE(expected || (sig == SIGKILL && name[0] == '.'))
          << "left in the map dir: " << name;
    }
    if (sig != SIGKILL) {
      EXPECT_EQ(hiddenEntries(dir), std::set<std::string>{}) << "temp entries after SIGTERM";
      EXPECT_EQ(entryNames(parent), std::set<std::string>{"m"})
          << "staging entries beside the map dir after SIGTERM";
    }

    // The next run puts the old map back and removes whatever a killed run left.
    writeOldMap();
    if (::testing::Test::HasFatalFailure()) return;
    EXPECT_TRUE(readMapPair(dir) == coarse) << "the next run did not write the old map";
    EXPECT_EQ(hiddenEntries(dir), std::set<std::string>{})
        << "the next run did not clean the killed run's temp entries";
    EXPECT_EQ(entryNames(parent), std::set<std::string>{"m"})
        << "the next run did not clean the killed run's staging entries";
    EXPECT_EQ(entryNames(dir), (std::set<std::string>{"map.pgm", "map.yaml", "notes.txt"}));
  }
}

TEST(Interrupt, MapKilledMidRunLeavesTheOldOrTheNewMapWhole) { checkMapInterrupted(SIGKILL); }

TEST(Interrupt, MapTerminatedMidRunLeavesNoTempEntries) { checkMapInterrupted(SIGTERM); }

/// D11: `localize` signalled mid-run. The output directory holds the user's est.tum.tmp
/// and, on every other iteration, an old est.tum.
void checkLocalizeInterrupted(int sig) {
  ScratchDir tmp;
  const fs::path c = tmp.file("case");
  copyDirectoryFiles(bundled("fr079-tracking"), c);
  const auto args = [&](const fs::path& out) {
    return Args{"localize",
                "--case",
                str(c),
                "--method",
                "posecell",
                "--seed",
                "1",
                "--threads",
                "1",
                "--output",
                str(out / "est.tum"),
                "--events",
                str(out / "events.csv"),
                "--summary-json",
                str(out / "summary.json")};
  };
  const fs::path ref = tmp.file("ref");
  fs::create_directories(ref);
  const ProcessResult full = bioloc(args(ref));
  ASSERT_TRUE(full.exited && full.exit_code == 0) << full.describe();
  const std::string estimate = readBytes(ref / "est.tum");
  const std::string events = readBytes(ref / "events.csv");
  ASSERT_FALSE(estimate.empty());

  const std::string mine = "the user's own est.tum.tmp\n";
  const std::string old = "old estimate\n";
  const fs::path out = tmp.file("out");
  int i = 0;
  for (const SignalPoint& point : kProgressPoints) {
    const bool with_old = (i++ % 2) == 1;
    SCOPED_TRACE("signal " + std::to_string(sig) + " " + point.describe(full.wall) +
                 (with_old ? ", over an old est.tum" : ""));
    fs::remove_all(out);
    fs::create_directories(out);
    writeBytes(out / "est.tum.tmp", mine);
    if (with_old) writeBytes(out / "est.tum", old);

    const std::set<std::string> names_before = entryNames(out);
    const ProcessResult r = bioloc(args(out), signalAt(sig, point, full.wall));
    EXPECT_TRUE(finishedOrEndedBy(r, sig));
    const bool finished = r.exited && r.exit_code == 0;
    // Ended while it still localized (the progress line, which ends before the writes,
    // had not ended): nothing new at all, the old est.tum as it was.
    const bool mid_run = r.signaled && r.output.find('\n') == std::string::npos;
    if (mid_run && sig != SIGKILL) {
      EXPECT_EQ(entryNames(out), names_before) << "new files after SIGTERM mid-run";
    }
    if (mid_run && with_old) {
      EXPECT_TRUE(sameBytes(readBytes(out / "est.tum"), old)) << "the old est.tum changed";
    }

    EXPECT_TRUE(sameBytes(readBytes(out / "est.tum.tmp"), mine)) << "the user's file was touched";
    if (fs::exists(out / "est.tum")) {
      const std::string now = readBytes(out / "est.tum");
      EXPECT_TRUE((with_old && now == old) || now == estimate)
          << "est.tum is neither the old file nor the complete estimate (" << now.size() << " of "
          << estimate.size() << " bytes)";
    } else {
      EXPECT_FALSE(with_old) << "the old est.tum is gone";
      EXPECT_FALSE(finished);
    }
    if (fs::exists(out / "events.csv")) {
      EXPECT_TRUE(sameBytes(readBytes(out / "events.csv"), events));
    }
    if (fs::exists(out / "summary.json")) {
      EXPECT_NO_THROW({
        const auto summary = nlohmann::json::parse(readBytes(out / "summary.json"));
        (void)summary;
      }) << "a truncated summary.json";
    }
    if (finished) {
      EXPECT_TRUE(sameBytes(readBytes(out / "est.tum"), estimate));
      EXPECT_TRUE(fs::exists(out / "events.csv"));
      EXPECT_TRUE(fs::exists(out / "summary.json"));
    }
    // No new file but the outputs: no temp file after SIGTERM; after SIGKILL a hidden temp
    // file may remain (where the file system has no anonymous temp files).
    for (const std::string& name : entryNames(out)) {
      const bool expected = name == "est.tum" || name == "est.tum.tmp" || name == "events.csv" ||
                            name == "summary.json";
      EXPECT_TRUE(expected || (sig == SIGKILL && name[0] == '.')) << "new file: " << name;
    }
  }
}

TEST(Interrupt, LocalizeTerminatedLeavesNoNewFileAndKeepsTheOldEstimate) {
  checkLocalizeInterrupted(SIGTERM);
}

TEST(Interrupt, LocalizeKilledLeavesTheOldOrTheCompleteEstimate) {
  checkLocalizeInterrupted(SIGKILL);
}

/// D11: `simulate` interrupted by SIGTERM, into a new directory or over an old case.
void checkSimulateTerminated(bool over_old_case) {
  ScratchDir tmp;
  const auto args = [](const fs::path& out, const char* seed, bool force) {
    Args a = shortCaseSimulateArgs(out, "300");
    a[6] = seed;
    a.erase(std::find(a.begin(), a.end(), "--quiet"));  // the progress line marks the writes
    if (force) a.push_back("--force");
    return a;
  };
  const ProcessResult full = bioloc(args(tmp.file("ref"), "1", false));
  ASSERT_TRUE(full.exited && full.exit_code == 0) << full.describe();
  const TreeSnapshot fresh = snapshotTree(tmp.file("ref"));
  ASSERT_EQ(fresh.size(), 5u);

  const fs::path parent = tmp.file("p");
  const fs::path out = parent / "case";
  const std::string notes = "the user's notes\n";
  TreeSnapshot old;
  const auto reset = [&] {
    fs::remove_all(parent);
    fs::create_directories(parent);
    if (!over_old_case) return;
    const ProcessResult r = bioloc(args(out, "2", false));  // another maze
    ASSERT_TRUE(r.exited && r.exit_code == 0) << r.describe();
    writeBytes(out / "notes.txt", notes);
    old = snapshotTree(out);
  };

  for (const SignalPoint& point : kProgressPoints) {
    SCOPED_TRACE("SIGTERM " + point.describe(full.wall));
    reset();
    if (::testing::Test::HasFatalFailure()) return;
    const ProcessResult r =
        bioloc(args(out, "1", over_old_case), signalAt(SIGTERM, point, full.wall));
    EXPECT_TRUE(finishedOrEndedBy(r, SIGTERM));
    const bool finished = r.exited && r.exit_code == 0;

    // Nothing beside the case: no staging directory, no run.log.tmp.
    const std::set<std::string> beside = entryNames(parent);
    EXPECT_TRUE(beside.empty() || beside == std::set<std::string>{"case"})
        << "left beside the case: " << joinNames(beside);
    if (!fs::exists(out)) {
      EXPECT_FALSE(over_old_case) << "the old case is gone";
      EXPECT_FALSE(finished);
      continue;
    }
    TreeSnapshot now = snapshotTree(out);
    if (over_old_case) {
      ASSERT_TRUE(now.count("notes.txt") == 1) << "the user's file is gone";
      EXPECT_TRUE(sameBytes(now.at("notes.txt").content, notes));
      if (now == old) continue;  // the old case, whole
      now.erase("notes.txt");
    }
    EXPECT_EQ(treeChanges(fresh, now), "") << "neither the old case nor the complete new one";
    EXPECT_EQ(now.size(), fresh.size()) << "extra entries in the case";
  }
}

TEST(Interrupt, SimulateTerminatedLeavesNoCaseOrACompleteOne) { checkSimulateTerminated(false); }

TEST(Interrupt, SimulateTerminatedOverAnOldCaseLeavesTheOldOrTheNewCaseWhole) {
  checkSimulateTerminated(true);
}

}  // namespace
}  // namespace bioloc::test
