// The bundled simulated cases (data/sim-maze-*) are what the simulator makes today, with the
// command in each case's README.md.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "bioloc/frontend/carmen_reader.hpp"
#include "bioloc/frontend/case_directory.hpp"
#include "bioloc/frontend/sim/case_simulator.hpp"
#include "bioloc/frontend/tum_io.hpp"
#include "sim/sim_test_support.hpp"

namespace bioloc::sim {
namespace {

namespace fs = std::filesystem;

class BundledCase : public ::testing::TestWithParam<const char*> {
 protected:
  [[nodiscard]] static fs::path bundled() {
    return fs::path(BIOLOC_DATA_DIR) / (std::string("sim-maze-") + GetParam());
  }
  // bioloc simulate --world maze --scenario <s> --seed 1 --beams 144
  [[nodiscard]] static SimConfig config() {
    SimConfig c;
    c.world = "maze";
    c.scenario = parseScenario(GetParam());
    c.seed = 1;
    c.lidar.beams = 144;
    return c;
  }
};

TEST_P(BundledCase, RegeneratesByteForByte) {
  ASSERT_TRUE(fs::is_directory(bundled())) << bundled();
  test::TempDir dir;
  simulateCase(config(), dir.path());
  for (const char* name : {"map.yaml", "map.pgm", "run.log", "groundtruth.tum", "meta.json"}) {
    const std::string expected = test::readBytes(bundled() / name);
    ASSERT_FALSE(expected.empty()) << name;
    EXPECT_TRUE(expected == test::readBytes(dir.path() / name))
        << name << " differs: the simulator changed; regenerate the bundled cases (README.md)";
  }
}

TEST_P(BundledCase, ReadsBackWithTheFigures) {
  const CaseDirectory dir{bundled()};
  const CaseMeta meta = readCaseMeta(dir.meta());
  EXPECT_EQ(meta.scenario, GetParam());
  EXPECT_EQ(meta.initial_pose.has_value(), meta.scenario != "global");
  EXPECT_EQ(meta.kidnaps.size(), meta.scenario == "kidnap" ? 2u : 0u);
  const Trajectory truth = readTum(dir.groundTruth());
  EXPECT_EQ(truth.size(), 2001u);
  EXPECT_DOUBLE_EQ(truth.back().stamp, 200.0);
  carmen::LogReader reader(dir.runLog());
  while (reader.next()) {
  }
  EXPECT_EQ(reader.stats().laser, 2001u);
  EXPECT_EQ(reader.stats().truepos, 2001u);
  EXPECT_EQ(reader.stats().odom, 4001u);
  EXPECT_TRUE(fs::exists(bundled() / "README.md"));
}

INSTANTIATE_TEST_SUITE_P(Maze, BundledCase, ::testing::Values("tracking", "global", "kidnap"));

}  // namespace
}  // namespace bioloc::sim
