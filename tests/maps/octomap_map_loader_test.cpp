#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "bioloc/core/error.hpp"
#include "bioloc/maps/map_loader.hpp"
#include "bioloc/maps/octomap_slicer.hpp"
#include "bioloc/maps/ros_map_io.hpp"
#include "maps/map_test_support.hpp"
#include "maps/octomap_test_trees.hpp"

namespace bioloc {
namespace {

namespace fs = std::filesystem;

fs::path dataFile(const std::string& relative) { return fs::path(BIOLOC_DATA_DIR) / relative; }

template <typename F>
std::string inputErrorAbout(const fs::path& path, F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), path.string()) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no InputError for " << path;
  return {};
}

TEST(MapLoader, RosMapsLoadAsWithLoadRosMap) {
  const fs::path yaml = dataFile("test_maps/corridor.yaml");
  EXPECT_EQ(loadMap(yaml).cells().cells, loadRosMap(yaml).cells().cells);
}

TEST(MapLoader, OctomapsAreSlicedOverTheBand) {
  const fs::path bt = dataFile("octomap/geb079.bt");
  MapLoadOptions options;
  options.z_min = 0.16;
  options.z_max = 1.6;
  const OccupancyGrid grid = loadMap(bt, options);
  EXPECT_EQ(grid.cells().cells, loadOctomapSlice(bt, {0.16, 1.6, 0.0}).cells().cells);
  options.resolution = 0.24;
  EXPECT_DOUBLE_EQ(loadMap(bt, options).geometry().resolution, 0.24);
}

TEST(MapLoader, FullOctomapFilesAndUpperCaseExtensionsWork) {
  octomap::OcTree tree(0.1);
  test::setBlock(tree, 0, 0, 0, 2, true);
  test::setBlock(tree, 2, 0, 0, 1, false);
  const fs::path dir = test::freshTestDir();
  test::writeFile(dir / "tree.ot", test::fullBytes(tree));
  test::writeFile(dir / "TREE.BT", test::binaryBytes(tree));
  MapLoadOptions options;
  options.z_min = 0.0;
  options.z_max = 0.2;
  const OccupancyGrid full = loadMap(dir / "tree.ot", options);
  EXPECT_EQ(full.count(Occupancy::Occupied), 4u);
  EXPECT_EQ(full.count(Occupancy::Free), 1u);
  EXPECT_EQ(loadMap(dir / "TREE.BT", options).cells().cells, full.cells().cells);
}

TEST(MapLoader, MisuseNamesTheFile) {
  const fs::path bt = dataFile("octomap/geb079.bt");
  const std::string no_band = inputErrorAbout(bt, [&] { loadMap(bt, {}); });
  EXPECT_NE(no_band.find("height band"), std::string::npos) << no_band;
  MapLoadOptions only_min;
  only_min.z_min = 0.2;
  inputErrorAbout(bt, [&] { loadMap(bt, only_min); });

  const fs::path yaml = dataFile("test_maps/corridor.yaml");
  MapLoadOptions band;
  band.z_min = 0.0;
  band.z_max = 1.0;
  inputErrorAbout(yaml, [&] { loadMap(yaml, band); });

  const fs::path pgm = dataFile("test_maps/corridor.pgm");
  const std::string unknown = inputErrorAbout(pgm, [&] { loadMap(pgm, {}); });
  EXPECT_NE(unknown.find("unknown map format"), std::string::npos) << unknown;

  MapLoadOptions inverted;
  inverted.z_min = 1.0;
  inverted.z_max = 0.0;
  EXPECT_THROW(loadMap(bt, inverted), ConfigError);
}

}  // namespace
}  // namespace bioloc
