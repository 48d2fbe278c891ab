// The bundled simulated cases (data/sim-maze-*, data/sim-hall-*, data/sim-campus-*) are what
// the simulator makes today, with the command in each case's README.md.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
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

// bioloc simulate --world campus --free-area 20000 --scenario <s> --seed 1 --map-resolution 0.1
//     --gzip-log --duration 600 --rate 5 --beams 180 --range-max 20 --cruise-speed 0.5,1.5
class BundledCampusCase : public ::testing::TestWithParam<const char*> {
 protected:
  [[nodiscard]] static fs::path bundled() {
    return fs::path(BIOLOC_DATA_DIR) / (std::string("sim-campus-") + GetParam());
  }
  [[nodiscard]] static SimConfig config() {
    SimConfig c;
    c.world = "campus";
    c.free_area = 20000.0;
    c.scenario = parseScenario(GetParam());
    c.seed = 1;
    c.map_resolution = 0.1;
    c.gzip_log = true;
    c.duration = 600.0;
    c.lidar.rate = 5.0;
    c.lidar.beams = 180;
    c.lidar.range_max = 20.0;
    c.motion.min_cruise_speed = 0.5;
    c.motion.max_cruise_speed = 1.5;
    return c;
  }
};

TEST_P(BundledCampusCase, RegeneratesByteForByte) {
  ASSERT_TRUE(fs::is_directory(bundled())) << bundled();
  test::TempDir dir;
  simulateCase(config(), dir.path());
  for (const char* name : {"map.yaml", "map.pgm", "run.log.gz", "groundtruth.tum", "meta.json"}) {
    const std::string expected = test::readBytes(bundled() / name);
    ASSERT_FALSE(expected.empty()) << name;
    EXPECT_TRUE(expected == test::readBytes(dir.path() / name))
        << name << " differs: the simulator changed; regenerate the bundled cases (README.md)";
  }
}

// At least 20 000 m² of free space at 0.1 m, and a robot that drives across it.
TEST_P(BundledCampusCase, IsALargeMapWithALongRun) {
  const CaseDirectory dir{bundled()};
  ASSERT_EQ(dir.runLog(), bundled() / "run.log.gz");
  const CaseMeta meta = readCaseMeta(dir.meta());
  EXPECT_EQ(meta.scenario, GetParam());
  EXPECT_EQ(meta.initial_pose.has_value(), meta.scenario != "global");
  EXPECT_EQ(meta.extra.at("free_area"), 20000.0);
  const Trajectory truth = readTum(dir.groundTruth());
  ASSERT_EQ(truth.size(), 3001u);
  double travelled = 0.0;
  for (std::size_t i = 1; i < truth.size(); ++i) {
    travelled +=
        std::hypot(truth[i].pose.x - truth[i - 1].pose.x, truth[i].pose.y - truth[i - 1].pose.y);
  }
  EXPECT_GT(travelled, 300.0);
  carmen::LogReader reader(dir.runLog());
  while (reader.next()) {
  }
  EXPECT_EQ(reader.stats().laser, 3001u);
  EXPECT_EQ(reader.stats().odom, 12001u);
  EXPECT_TRUE(fs::exists(bundled() / "README.md"));
}

INSTANTIATE_TEST_SUITE_P(Campus, BundledCampusCase, ::testing::Values("tracking", "global"));

INSTANTIATE_TEST_SUITE_P(Maze, BundledCase, ::testing::ValuesIn(kMaze));
INSTANTIATE_TEST_SUITE_P(Hall, BundledCase, ::testing::ValuesIn(kHall));

}  // namespace
}  // namespace bioloc::sim
