// End-to-end: a comparison study writes consistent results for every run.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_test_support.hpp"

namespace bioloc::test {
namespace {

TEST(CliCompare, WritesResultsForEveryMethodAndRun) {
  TempDir tmp;
  const CommandResult r =
      runBioloc("compare --case " + dataPath("sim-maze-tracking") +
                " --methods mcl,posecell --runs 2 --no-plots --quiet --output " + tmp.file("out"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("Dist [m]"), std::string::npos) << r.output;
  const auto j = nlohmann::json::parse(readBytes(tmp.file("out/results.json")));
  for (const char* method : {"mcl", "posecell"}) {
    const auto& m = j.at("methods").at(method);
    ASSERT_EQ(m.at("runs").size(), 2u) << method;
    double sum = 0.0;
    for (const auto& run : m.at("runs")) {
      EXPECT_EQ(run.at("whole_run").at("n").get<int>(), 2001);
      sum += run.at("whole_run").at("mean_dist").get<double>();
      EXPECT_GT(run.at("cost").at("ms_per_update").get<double>(), 0.0);
    }
    EXPECT_NEAR(m.at("mean_whole_run").at("mean_dist").get<double>(), sum / 2, 1e-12);
  }
  // Different seeds give different MCL runs; each estimate file is the one evaluated.
  EXPECT_NE(readBytes(tmp.file("out/mcl-run1.tum")), readBytes(tmp.file("out/mcl-run2.tum")));
  const CommandResult ev =
      runBioloc("evaluate --estimate " + tmp.file("out/mcl-run2.tum") + " --groundtruth " +
                dataPath("sim-maze-tracking/groundtruth.tum") + " --json " + tmp.file("ev.json"));
  ASSERT_EQ(ev.exit_code, 0) << ev.output;
  const auto e = nlohmann::json::parse(readBytes(tmp.file("ev.json")));
  EXPECT_DOUBLE_EQ(
      e.at("whole_run").at("mean_dist").get<double>(),
      j.at("methods").at("mcl").at("runs").at(1).at("whole_run").at("mean_dist").get<double>());
  const std::string csv = readBytes(tmp.file("out/results.csv"));
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5) << csv;  // header + 4 runs
}

TEST(CliCompare, UnknownMethodIsAnError) {
  TempDir tmp;
  const CommandResult r = runBioloc("compare --case " + dataPath("sim-maze-tracking") +
                                    " --methods mcl,ekf --output " + tmp.file("o"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("ekf"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace bioloc::test
