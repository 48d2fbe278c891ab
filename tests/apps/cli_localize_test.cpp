// End-to-end: localize + evaluate on the bundled simulated maze, both methods.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_test_support.hpp"

namespace bioloc::test {
namespace {

// Runs localize then evaluate --json and returns the evaluation.
nlohmann::json localizeAndEvaluate(const TempDir& tmp, const std::string& case_name,
                                   const std::string& args, const std::string& tag) {
  const std::string est = tmp.file(tag + ".tum");
  const CommandResult loc = runBioloc("localize --case " + dataPath(case_name) + " " + args +
                                      " --output " + est + " --quiet");
  EXPECT_EQ(loc.exit_code, 0) << loc.output;
  const CommandResult ev =
      runBioloc("evaluate --estimate " + est + " --groundtruth " + dataPath(case_name) +
                "/groundtruth.tum --meta " + dataPath(case_name) + "/meta.json --json " +
                tmp.file(tag + ".json"));
  EXPECT_EQ(ev.exit_code, 0) << ev.output;
  return nlohmann::json::parse(readBytes(tmp.file(tag + ".json")));
}

TEST(CliLocalize, MclTracksTheSimulatedMaze) {
  TempDir tmp;
  const auto j = localizeAndEvaluate(tmp, "sim-maze-tracking", "--method mcl", "mcl");
  const auto& w = j.at("whole_run");
  EXPECT_EQ(w.at("n").get<int>(), 2001) << "one pose per scan, from the first one on";
  EXPECT_LT(w.at("mean_dist").get<double>(), 0.03);
  EXPECT_LT(w.at("max_dist").get<double>(), 0.2);
  EXPECT_TRUE(j.at("convergence").at("converged").get<bool>());
}

TEST(CliLocalize, PoseCellsTrackTheSimulatedMaze) {
  TempDir tmp;
  const auto j = localizeAndEvaluate(tmp, "sim-maze-tracking", "--method posecell", "pc");
  const auto& w = j.at("whole_run");
  EXPECT_EQ(w.at("n").get<int>(), 2001);
  EXPECT_LT(w.at("mean_dist").get<double>(), 0.032);
  EXPECT_LT(w.at("rmse_dist").get<double>(), 0.037);
}

TEST(CliLocalize, SameOutputForOneAndTwoThreads) {
  TempDir tmp;
  for (const char* method : {"mcl", "posecell"}) {
    for (const char* threads : {"1", "2"}) {
      const CommandResult r =
          runBioloc("localize --case " + dataPath("sim-maze-tracking") + " --method " + method +
                    " --threads " + threads + " --output " +
                    tmp.file(std::string(method) + threads + ".tum") + " --quiet");
      ASSERT_EQ(r.exit_code, 0) << r.output;
    }
    EXPECT_EQ(readBytes(tmp.file(std::string(method) + "1.tum")),
              readBytes(tmp.file(std::string(method) + "2.tum")))
        << method << ": results must not depend on the thread count";
  }
}

TEST(CliLocalize, MclSeedChangesTheRunAndRepeatsExactly) {
  TempDir tmp;
  for (const char* run : {"a", "b"}) {
    ASSERT_EQ(runBioloc("localize --case " + dataPath("sim-maze-tracking") +
                        " --method mcl --seed 7 --quiet --output " + tmp.file(run))
                  .exit_code,
              0);
  }
  ASSERT_EQ(runBioloc("localize --case " + dataPath("sim-maze-tracking") +
                      " --method mcl --seed 8 --quiet --output " + tmp.file("c"))
                .exit_code,
            0);
  EXPECT_EQ(readBytes(tmp.file("a")), readBytes(tmp.file("b")));
  EXPECT_NE(readBytes(tmp.file("a")), readBytes(tmp.file("c")));
}

TEST(CliLocalize, ConfigFileOverridesAndBadKeysAreRejected) {
  TempDir tmp;
  std::ofstream(tmp.file("ok.yaml")) << "mcl:\n  max_particles: 700\n  min_particles: 100\n";
  const CommandResult dump =
      runBioloc("localize --method mcl --config " + tmp.file("ok.yaml") + " --dump-config");
  ASSERT_EQ(dump.exit_code, 0) << dump.output;
  EXPECT_NE(dump.output.find("max_particles: 700"), std::string::npos) << dump.output;

  std::ofstream(tmp.file("bad.yaml")) << "mcl:\n  max_particles: 700\n  max_partcles: 9\n";
  const CommandResult bad =
      runBioloc("localize --method mcl --config " + tmp.file("bad.yaml") + " --dump-config");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find(tmp.file("bad.yaml") + ":3:"), std::string::npos) << bad.output;
  EXPECT_NE(bad.output.find("max_partcles"), std::string::npos) << bad.output;
}

TEST(CliLocalize, DumpedConfigReadsBackToTheSameConfig) {
  TempDir tmp;
  const CommandResult a = runBioloc("localize --preset paper --dump-config");
  ASSERT_EQ(a.exit_code, 0) << a.output;
  std::ofstream(tmp.file("paper.yaml")) << a.output;
  const CommandResult b =
      runBioloc("localize --config " + tmp.file("paper.yaml") + " --dump-config");
  ASSERT_EQ(b.exit_code, 0) << b.output;
  EXPECT_EQ(a.output, b.output);
  EXPECT_NE(a.output.find("observation: occupancy_max"), std::string::npos);
  EXPECT_NE(a.output.find("refinement: false"), std::string::npos);
}

}  // namespace
}  // namespace bioloc::test
