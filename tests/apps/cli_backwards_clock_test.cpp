// End-to-end: a log whose clock jumps back still gives a trajectory file, in stamp order,
// with a warning (docs/ROBUSTNESS.md).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_test_support.hpp"

namespace bioloc::test {
namespace {

TEST(CliBackwardsClock, LocalizeWritesTheTrajectoryInStampOrderAndWarns) {
  TempDir tmp;
  // The first 400 lines of the simulated log, then lines 200-400 again: the clock jumps
  // back by about 5 s and the robot seems to repeat a stretch of its path.
  std::ifstream in(dataPath("sim-maze-tracking/run.log"));
  std::vector<std::string> lines;
  for (std::string line; lines.size() < 400 && std::getline(in, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 400u);
  {
    std::ofstream out(tmp.file("back.log"));
    for (const std::string& l : lines) out << l << '\n';
    for (std::size_t i = 200; i < lines.size(); ++i) {
      if (lines[i].rfind("#", 0) != 0) out << lines[i] << '\n';
    }
  }
  const CommandResult r = runBioloc(
      "localize --map " + dataPath("sim-maze-tracking/map.yaml") + " --log " +
      tmp.file("back.log") +
      " --method posecell --initial-pose 14.25,4.95,2.3561944901923493 --quiet --output " +
      tmp.file("est.tum"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("clock goes backwards"), std::string::npos) << r.output;
  std::ifstream tum(tmp.file("est.tum"));
  double previous = -1.0;
  std::size_t poses = 0;
  for (std::string line; std::getline(tum, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    double stamp = 0.0;
    fields >> stamp;
    EXPECT_GE(stamp, previous);
    previous = stamp;
    ++poses;
  }
  EXPECT_GT(poses, 100u);
}

}  // namespace
}  // namespace bioloc::test
