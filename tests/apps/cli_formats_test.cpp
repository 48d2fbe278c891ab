// End-to-end checks of the CLI on the bundled data: info, convert, map, bad input.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>

#include "cli_test_support.hpp"

namespace bioloc::test {
namespace {

TEST(CliInfo, BundledCasesPrintSaneFigures) {
  for (const char* name : {"sim-maze-tracking", "sim-maze-global", "sim-maze-kidnap",
                           "fr079-tracking", "fr079-kidnap"}) {
    const CommandResult r = runBioloc("info " + dataPath(name));
    ASSERT_EQ(r.exit_code, 0) << name << "\n" << r.output;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.output, m, std::regex(R"(groundtruth (\d+) poses)")))
        << r.output;
    const int poses = std::stoi(m[1]);
    ASSERT_TRUE(std::regex_search(r.output, m, std::regex(R"(messages +(\d+) laser)"))) << r.output;
    EXPECT_EQ(std::stoi(m[1]), poses) << name << ": one ground-truth pose per scan";
    ASSERT_TRUE(std::regex_search(r.output, m, std::regex(R"(free +\d+ cells, ([0-9.]+) m\^2)")));
    EXPECT_GT(std::stod(m[1]), 50.0) << name;
  }
}

TEST(CliInfo, RealRadishLogCounts) {
  const CommandResult r = runBioloc("info " + dataPath("radish/freiburg-079-corrected.log.gz"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("4791 laser, 9725 odometry"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("4791 NEFF"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("360..360 beams from -90.00"), std::string::npos) << r.output;
}

TEST(CliConvert, RegeneratesTheBundledFreiburgCaseExactly) {
  TempDir tmp;
  const CommandResult r = runBioloc(
      "convert radish " + dataPath("radish/freiburg-079-corrected.log.gz") + " --output " +
      tmp.file("fr079") + " --source \"Radish, Freiburg building 079\" --gzip");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* file : {"groundtruth.tum", "meta.json", "map.yaml", "map.pgm"}) {
    EXPECT_EQ(readBytes(tmp.file(std::string("fr079/") + file)),
              readBytes(dataPath(std::string("fr079-tracking/") + file)))
        << file << " differs from the bundled case";
  }
  const auto meta = nlohmann::json::parse(readBytes(tmp.file("fr079/meta.json")));
  EXPECT_GE(meta.at("truth_in_free_fraction").get<double>(), 0.99);
}

TEST(CliConvert, RefusesToOverwriteWithoutForce) {
  TempDir tmp;
  std::ofstream(tmp.file("existing.txt")) << "x";
  const CommandResult r =
      runBioloc("convert radish " + dataPath("radish/freiburg-101-corrected.log.gz") +
                " --output " + tmp.file(""));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("--force"), std::string::npos) << r.output;
}

TEST(CliConvert, KeepEveryThinsTheRealLogAndRejectsZero) {
  TempDir tmp;
  const CommandResult r =
      runBioloc("convert radish " + dataPath("radish/freiburg-101-corrected.log.gz") +
                " --output " + tmp.file("fr101") + " --keep-every 5");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("59 of 292 in the source"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("1 scan in 5 kept; 233 dropped"), std::string::npos) << r.output;
  const auto meta = nlohmann::json::parse(readBytes(tmp.file("fr101/meta.json")));
  EXPECT_EQ(meta.at("keep_every").get<int>(), 5);

  for (const char* bad : {"0", "-1", "x"}) {
    const CommandResult z =
        runBioloc("convert radish " + dataPath("radish/freiburg-101-corrected.log.gz") +
                  " --output " + tmp.file(std::string("bad") + bad) + " --keep-every " + bad);
    EXPECT_EQ(z.exit_code, 2) << bad << ": " << z.output;
    EXPECT_NE(z.output.find("--keep-every"), std::string::npos) << z.output;
  }
}

TEST(CliMap, MapsTheSimulatedCaseFromTruePoses) {
  TempDir tmp;
  const CommandResult r = runBioloc("map --log " + dataPath("sim-maze-tracking/run.log") +
                                    " --poses truepos --output " + tmp.file("m"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("from 2001 scans"), std::string::npos) << r.output;
  const CommandResult info = runBioloc("info " + tmp.file("m/map.yaml"));
  ASSERT_EQ(info.exit_code, 0) << info.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(info.output, m, std::regex(R"(free +\d+ cells, ([0-9.]+) m\^2)")));
  // The simulated maze has about 167 m² of free space; mapping from 2001 scans sees most of it.
  EXPECT_GT(std::stod(m[1]), 120.0);
  EXPECT_LT(std::stod(m[1]), 200.0);
}

TEST(CliErrors, BadInputGivesOneLineNamingFileAndLine) {
  TempDir tmp;
  std::ofstream(tmp.file("bad.log")) << "ODOM 0 0 0 0 0 0 1 host 1\nFLASER 3 1.0 2.0\n";
  const CommandResult r = runBioloc("info " + tmp.file("bad.log"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find(tmp.file("bad.log") + ":2:"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;

  std::ofstream(tmp.file("bad.yaml")) << "image: x.pgm\norigin: [0, 0, 0]\n";
  const CommandResult y = runBioloc("info " + tmp.file("bad.yaml"));
  EXPECT_EQ(y.exit_code, 2);
  EXPECT_NE(y.output.find("resolution"), std::string::npos) << y.output;
}

TEST(CliErrors, UsageErrorsExplainThemselves) {
  const CommandResult r = runBioloc("localize --method nonsense");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("nonsense"), std::string::npos) << r.output;
  const CommandResult h = runBioloc("localize --help");
  EXPECT_EQ(h.exit_code, 0);
  EXPECT_NE(h.output.find("Examples:"), std::string::npos);
}

}  // namespace
}  // namespace bioloc::test
