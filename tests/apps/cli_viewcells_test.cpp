// End-to-end: the local view cells recover the kidnapped robot on the bundled cases, and the
// mapping pass regenerates the bundled landmarks.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_test_support.hpp"

namespace bioloc::test {
namespace {

// Localizes a case with pose cells (the case's landmarks unless `extra` says otherwise) and
// returns `bioloc evaluate --json` of the result.
nlohmann::json localizeAndEvaluate(const TempDir& tmp, const std::string& case_name,
                                   const std::string& extra = "") {
  const std::string dir = dataPath(case_name);
  const CommandResult run =
      runBioloc("localize --case " + dir + " --method posecell --quiet --output " +
                tmp.file("est.tum") + " --events " + tmp.file("events.csv") + " " + extra);
  EXPECT_EQ(run.exit_code, 0) << run.output;
  const CommandResult ev =
      runBioloc("evaluate --estimate " + tmp.file("est.tum") + " --groundtruth " + dir +
                "/groundtruth.tum --meta " + dir + "/meta.json --json " + tmp.file("ev.json"));
  EXPECT_EQ(ev.exit_code, 0) << ev.output;
  return nlohmann::json::parse(readBytes(tmp.file("ev.json")));
}

void expectRecoveredWithin(const nlohmann::json& report, double seconds) {
  ASSERT_EQ(report.at("kidnaps").size(), 2u);
  for (const auto& k : report.at("kidnaps")) {
    ASSERT_TRUE(k.at("recovered").get<bool>()) << "kidnap at " << k.at("t");
    EXPECT_LE(k.at("recovery_time_s").get<double>(), seconds) << "kidnap at " << k.at("t");
  }
}

std::size_t lines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

TEST(CliViewCells, SimulatedKidnapsAreRecoveredWithinFiveSeconds) {
  TempDir tmp;
  const nlohmann::json report = localizeAndEvaluate(tmp, "sim-maze-kidnap");
  expectRecoveredWithin(report, 5.0);
  // The landmarks spoke: the events file has a row per injection.
  EXPECT_GT(lines(readBytes(tmp.file("events.csv"))), 1u);
  EXPECT_LT(report.at("after_convergence").at("mean_dist").get<double>(), 0.05);
}

TEST(CliViewCells, RealFreiburgKidnapsAreRecoveredWithinTenSeconds) {
  TempDir tmp;
  expectRecoveredWithin(localizeAndEvaluate(tmp, "fr079-kidnap"), 10.0);
}

TEST(CliViewCells, InjectionsAreTheSameForOneAndTwoThreads) {
  TempDir tmp;
  for (const char* threads : {"1", "2"}) {
    const CommandResult r = runBioloc(
        "localize --case " + dataPath("sim-maze-kidnap") + " --method posecell --quiet --threads " +
        threads + " --output " + tmp.file(std::string("est") + threads + ".tum") + " --events " +
        tmp.file(std::string("events") + threads + ".csv"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  EXPECT_EQ(readBytes(tmp.file("est1.tum")), readBytes(tmp.file("est2.tum")));
  EXPECT_EQ(readBytes(tmp.file("events1.csv")), readBytes(tmp.file("events2.csv")));
  EXPECT_GT(lines(readBytes(tmp.file("events1.csv"))), 1u);
}

TEST(CliViewCells, WithoutLandmarksNothingIsInjected) {
  TempDir tmp;
  localizeAndEvaluate(tmp, "sim-maze-kidnap", "--no-landmarks");
  EXPECT_EQ(lines(readBytes(tmp.file("events.csv"))), 1u);  // the header only
}

TEST(CliViewCells, MappingPassRegeneratesTheBundledSimulatedLandmarks) {
  // The bundled maze landmarks come from a second run through the same maze (another route
  // and noise than the cases'), mapped with its true poses.
  TempDir tmp;
  const CommandResult sim = runBioloc(
      "simulate --world maze --scenario tracking --seed 1 --run-seed 2 --duration 400 --output " +
      tmp.file("mapping-run"));
  ASSERT_EQ(sim.exit_code, 0) << sim.output;
  const CommandResult map = runBioloc("map --log " + tmp.file("mapping-run/run.log") +
                                      " --poses truepos --output " + tmp.file("mapped"));
  ASSERT_EQ(map.exit_code, 0) << map.output;
  EXPECT_NE(map.output.find("view cells"), std::string::npos) << map.output;
  const std::string bundled = readBytes(dataPath("sim-maze-kidnap/landmarks.txt"));
  EXPECT_EQ(readBytes(tmp.file("mapped/landmarks.txt")), bundled);
  EXPECT_EQ(readBytes(dataPath("sim-maze-tracking/landmarks.txt")), bundled);
  EXPECT_EQ(readBytes(dataPath("sim-maze-global/landmarks.txt")), bundled);
}

TEST(CliViewCells, MappingPassRegeneratesTheBundledHallLandmarks) {
  TempDir tmp;
  const CommandResult sim = runBioloc(
      "simulate --world hall --scenario tracking --seed 18 --run-seed 2 --duration 400 --output " +
      tmp.file("mapping-run"));
  ASSERT_EQ(sim.exit_code, 0) << sim.output;
  const CommandResult map = runBioloc("map --log " + tmp.file("mapping-run/run.log") +
                                      " --poses truepos --output " + tmp.file("mapped"));
  ASSERT_EQ(map.exit_code, 0) << map.output;
  const std::string bundled = readBytes(dataPath("sim-hall-kidnap/landmarks.txt"));
  EXPECT_EQ(readBytes(tmp.file("mapped/landmarks.txt")), bundled);
  EXPECT_EQ(readBytes(dataPath("sim-hall-tracking/landmarks.txt")), bundled);
  EXPECT_EQ(readBytes(dataPath("sim-hall-global/landmarks.txt")), bundled);
}

TEST(CliViewCells, MappingPassRegeneratesTheBundledFreiburgLandmarks) {
  TempDir tmp;
  const CommandResult map =
      runBioloc("map --log " + dataPath("radish/freiburg-079-corrected.log.gz") +
                " --poses laser --output " + tmp.file("mapped"));
  ASSERT_EQ(map.exit_code, 0) << map.output;
  const std::string bundled = readBytes(dataPath("fr079-kidnap/landmarks.txt"));
  EXPECT_EQ(readBytes(tmp.file("mapped/landmarks.txt")), bundled);
  EXPECT_EQ(readBytes(dataPath("fr079-tracking/landmarks.txt")), bundled);
}

TEST(CliViewCells, ABrokenLandmarksFileIsAnInputError) {
  TempDir tmp;
  {
    std::ofstream bad(tmp.file("bad.txt"));
    bad << "bioloc-landmarks 1\ncells 1\ncell 0 1 2 nan 0\n";
  }
  const CommandResult r =
      runBioloc("localize --case " + dataPath("sim-maze-kidnap") + " --landmarks " +
                tmp.file("bad.txt") + " --quiet --output " + tmp.file("est.tum"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("bad.txt:3"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace bioloc::test
