// End to end: the OctoMap and 3D-cloud commands.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "cli_test_support.hpp"

namespace bioloc::test {
namespace {

TEST(CliOctomap, MapSlicesAnOctomapIntoARosMap) {
  TempDir dir;
  const CommandResult r = runBioloc("map --octomap " + dataPath("octomap/geb079.bt") +
                                    " --z-min 0.16 --z-max 1.6 --output " + dir.file("m"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const CommandResult info = runBioloc("info " + dir.file("m/map.yaml"));
  ASSERT_EQ(info.exit_code, 0) << info.output;
  const CommandResult direct =
      runBioloc("info " + dataPath("octomap/geb079.bt") + " --z-min 0.16 --z-max 1.6");
  ASSERT_EQ(direct.exit_code, 0) << direct.output;
  // The same slice, read back from YAML+PGM or sliced directly: the same counts.
  const auto tail = [](const std::string& s) { return s.substr(s.find("  size")); };
  EXPECT_EQ(tail(info.output), tail(direct.output));
}

TEST(CliOctomap, AnOctomapWithoutABandIsAnInputError) {
  TempDir dir;
  const CommandResult r = runBioloc("localize --map " + dataPath("octomap/geb079.bt") + " --log " +
                                    dataPath("sim-maze-tracking/run.log") + " --output " +
                                    dir.file("e.tum") + " --quiet");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("height band"), std::string::npos) << r.output;
}

TEST(CliOctomap, ProjectScanWritesOneRowPerBeam) {
  TempDir dir;
  const CommandResult r =
      runBioloc("project-scan " + dataPath("octomap/scan.dat.gz") +
                " --z-min 0.2 --z-max 1.5 --beams 90 --output " + dir.file("scan.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string csv = readBytes(dir.file("scan.csv"));
  EXPECT_EQ(csv.rfind("beam,angle,range,x,y\n", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 91);
  const CommandResult bad = runBioloc("project-scan " + dataPath("octomap/scan.dat.gz") +
                                      " --z-min 2 --z-max 1 --output " + dir.file("x.csv"));
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
}

}  // namespace
}  // namespace bioloc::test
