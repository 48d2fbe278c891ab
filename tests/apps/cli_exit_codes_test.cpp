// The documented exit codes (docs/ROBUSTNESS.md): 2 for bad input, 3 for a resource limit.
#include <gtest/gtest.h>

#include <string>

#include "cli_process.hpp"
#include "support/scratch_files.hpp"

namespace bioloc::test {
namespace {

// A map of 100 x 100 cells of 100 m: 10 km on a side. Loading it is cheap; pose cells of
// 0.1 m over it would be 7e11 cells, beyond the network's limit.
void writeTenKilometreMap(const fs::path& dir) {
  std::string pgm = "P5\n100 100\n255\n";
  pgm.append(100 * 100, static_cast<char>(254));
  writeBytes(dir / "map.pgm", pgm);
  writeBytes(dir / "map.yaml",
             "image: map.pgm\nresolution: 100\norigin: [0, 0, 0]\nnegate: 0\n"
             "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
}

TEST(ExitCodes, APoseCellGridBeyondTheLimitExitsWithThree) {
  ScratchDir dir;
  writeTenKilometreMap(dir.path());
  const ProcessResult r =
      bioloc({"localize", "--map", dir.file("map.yaml").string(), "--log",
              bundled("sim-maze-tracking/run.log").string(), "--output",
              dir.file("est.tum").string(), "--quiet"});
  EXPECT_TRUE(r.exited && r.exit_code == 3) << r.describe();
  EXPECT_TRUE(contains(r.output, "bioloc: error: resource limit")) << r.describe();
  EXPECT_FALSE(fs::exists(dir.file("est.tum")));
}

TEST(ExitCodes, ABadInputFileExitsWithTwoNamingItsLine) {
  ScratchDir dir;
  writeBytes(dir.file("bad.tum"), "0 0 0 0 0 0 0 1\nnot a pose\n");
  const ProcessResult r = bioloc({"evaluate", "--estimate", dir.file("bad.tum").string(),
                                  "--groundtruth", dir.file("bad.tum").string()});
  EXPECT_TRUE(r.exited && r.exit_code == 2) << r.describe();
  EXPECT_TRUE(contains(r.output, "bad.tum:2:")) << r.describe();
}

}  // namespace
}  // namespace bioloc::test
