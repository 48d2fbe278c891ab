// The bundled simulated cases (data/sim-maze-*, data/sim-hall-*) are what the simulator makes
// today, with the command in each case's README.md.
#include <gtest/gtest.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "bioloc/frontend/carmen_reader.hpp"
#include "bioloc/frontend/case_directory.hpp"
#include "bioloc/frontend/sim/case_simulator.hpp"
#include "bioloc/frontend/tum_io.hpp"
#include "sim/sim_test_support.hpp"

namespace bioloc::sim {
namespace {

namespace fs = std::filesystem;

// One bundled case and the `bioloc simulate` arguments that made it.
struct Bundled {
  const char* world;
  const char* scenario;
  std::uint64_t seed;
  std::optional<std::uint64_t> run_seed;
  double duration;
  std::size_t scans;
  std::size_t odometry;
};

// bioloc simulate --world maze --scenario <s> --seed 1 --beams 144
constexpr Bundled kMaze[] = {{"maze", "tracking", 1, std::nullopt, 200.0, 2001, 4001},
                             {"maze", "global", 1, std::nullopt, 200.0, 2001, 4001},
                             {"maze", "kidnap", 1, std::nullopt, 200.0, 2001, 4001}};
// bioloc simulate --world hall --scenario <s> --seed 18 [--run-seed 32] --duration 120
//     --beams 144
constexpr Bundled kHall[] = {{"hall", "tracking", 18, std::nullopt, 120.0, 1201, 2401},
                             {"hall", "global", 18, std::nullopt, 120.0, 1201, 2401},
                             {"hall", "kidnap", 18, 32, 120.0, 1201, 2401}};

class BundledCase : public ::testing::TestWithParam<Bundled> {
 protected:
  [[nodiscard]] static fs::path bundled() {
    return fs::path(BIOLOC_DATA_DIR) /
           (std::string("sim-") + GetParam().world + "-" + GetParam().scenario);
  }
  [[nodiscard]] static SimConfig config() {
    SimConfig c;
    c.world = GetParam().world;
    c.scenario = parseScenario(GetParam().scenario);
    c.seed = GetParam().seed;
    c.run_seed = GetParam().run_seed;
    c.duration = GetParam().duration;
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
  EXPECT_EQ(meta.scenario, GetParam().scenario);
  EXPECT_EQ(meta.initial_pose.has_value(), meta.scenario != "global");
  EXPECT_EQ(meta.kidnaps.size(), meta.scenario == "kidnap" ? 2u : 0u);
  const Trajectory truth = readTum(dir.groundTruth());
  EXPECT_EQ(truth.size(), GetParam().scans);
  EXPECT_DOUBLE_EQ(truth.back().stamp, GetParam().duration);
  carmen::LogReader reader(dir.runLog());
  while (reader.next()) {
  }
  EXPECT_EQ(reader.stats().laser, GetParam().scans);
  EXPECT_EQ(reader.stats().truepos, GetParam().scans);
  EXPECT_EQ(reader.stats().odom, GetParam().odometry);
  EXPECT_TRUE(fs::exists(bundled() / "README.md"));
}

// The hall's cases pass the cue only after a stretch of the symmetric hall, and the kidnap
// case's teleports land out of the cue's sight.
TEST_P(BundledCase, HallCasesSeeTheCueOnlyAfterAWhile) {
  const CaseMeta meta = readCaseMeta(CaseDirectory{bundled()}.meta());
  if (std::string(GetParam().world) != "hall") {
    EXPECT_FALSE(meta.extra.contains("cue_visible"));
    return;
  }
  const auto sightings = meta.extra.at("cue_visible").get<std::vector<std::array<double, 2>>>();
  ASSERT_FALSE(sightings.empty());
  EXPECT_GT(sightings.front()[0], 20.0);
  for (const double kidnap : meta.kidnaps) {
    for (const auto& s : sightings) {
      EXPECT_FALSE(s[1] >= kidnap - 1.0 && s[0] <= kidnap + 5.0) << "kidnap at " << kidnap;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Maze, BundledCase, ::testing::ValuesIn(kMaze));
INSTANTIATE_TEST_SUITE_P(Hall, BundledCase, ::testing::ValuesIn(kHall));

}  // namespace
}  // namespace bioloc::sim
