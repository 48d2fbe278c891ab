// End to end: ground-relative slices (--z-reference ground) in map, info, localize and
// project-scan, and their option checks.
#include <gtest/gtest.h>

#include <string>

#include "cli_test_support.hpp"

namespace bioloc::test {
namespace {

// "occupied    N cells" of `bioloc info MAP.yaml`.
std::size_t occupiedCells(const std::string& info) {
  const std::size_t at = info.find("occupied    ");
  return at == std::string::npos ? 0 : std::stoul(info.substr(at + 12));
}

TEST(CliOctomapGround, TheCampusSliceFollowsTheGround) {
  TempDir dir;
  const std::string bt = dataPath("octomap/sim_campus.bt");
  const CommandResult fixed =
      runBioloc("map --octomap " + bt + " --z-min 0.3 --z-max 1.5 --output " + dir.file("a"));
  ASSERT_EQ(fixed.exit_code, 0) << fixed.output;
  const CommandResult ground =
      runBioloc("map --octomap " + bt + " --z-reference ground --z-min 0.3 --z-max 1.5 " +
                "--max-slope 30 --output " + dir.file("g"));
  ASSERT_EQ(ground.exit_code, 0) << ground.output;
  EXPECT_NE(ground.output.find("above the ground"), std::string::npos) << ground.output;
  const std::size_t fixed_occupied =
      occupiedCells(runBioloc("info " + dir.file("a/map.yaml")).output);
  const std::size_t ground_occupied =
      occupiedCells(runBioloc("info " + dir.file("g/map.yaml")).output);
  // The fixed band cuts the hills (tens of thousands of cells); the ground band does not.
  EXPECT_GT(fixed_occupied, 20000u);
  EXPECT_LT(ground_occupied, 5000u);
  EXPECT_GT(ground_occupied, 1000u);  // the buildings, the wall and the trees
}

TEST(CliOctomapGround, InfoPrintsTheHeightHistogramAndTheGroundRange) {
  const CommandResult r = runBioloc("info " + dataPath("octomap/geb079.bt") +
                                    " --z-reference ground --z-min 0.16 --z-max 1.6");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("occupied voxels by height"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("ground z"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("median 0.00 m"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("slice [0.16, 1.6] m above the ground"), std::string::npos) << r.output;
}

TEST(CliOctomapGround, GroundOptionsAreCheckedBeforeAnyWork) {
  TempDir dir;
  const std::string bt = dataPath("octomap/geb079.bt");
  // --max-slope without the ground reference would do nothing.
  const CommandResult slope = runBioloc(
      "map --octomap " + bt + " --z-min 0.2 --z-max 1 --max-slope 20 --output " + dir.file("m"));
  EXPECT_EQ(slope.exit_code, 2) << slope.output;
  EXPECT_NE(slope.output.find("--z-reference ground"), std::string::npos) << slope.output;
  const CommandResult name =
      runBioloc("map --octomap " + bt + " --z-min 0.2 --z-max 1 --z-reference floor --output " +
                dir.file("m"));
  EXPECT_EQ(name.exit_code, 2) << name.output;
  const CommandResult steep = runBioloc("info " + bt + " --z-reference ground --max-slope 90");
  EXPECT_EQ(steep.exit_code, 2) << steep.output;
  // A ROS map has no ground to measure from.
  const CommandResult ros = runBioloc(
      "localize --map " + dataPath("sim-maze-tracking/map.yaml") + " --z-reference ground --log " +
      dataPath("sim-maze-tracking/run.log") + " --output " + dir.file("e.tum") + " --quiet");
  EXPECT_EQ(ros.exit_code, 2) << ros.output;
  EXPECT_NE(ros.output.find("ground reference"), std::string::npos) << ros.output;
  const CommandResult cell =
      runBioloc("project-scan " + dataPath("octomap/scan.dat.gz") +
                " --z-min 0.2 --z-max 1.5 --ground-cell 0.5 --output " + dir.file("s.csv"));
  EXPECT_EQ(cell.exit_code, 2) << cell.output;
}

TEST(CliOctomapGround, ProjectScanCutsABandAboveTheLocalGround) {
  TempDir dir;
  const CommandResult r =
      runBioloc("project-scan " + dataPath("octomap/scan.dat.gz") +
                " --z-reference ground --z-min 0.2 --z-max 1.5 --output " + dir.file("scan.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("beams with a return"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace bioloc::test
