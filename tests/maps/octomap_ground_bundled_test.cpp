// The bundled indoor OctoMaps (data/octomap): a ground-relative slice over the band shifted by
// the floor's height is nearly the absolute slice of today. The shares are in docs/OCTOMAP.md.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "bioloc/maps/octomap_ground.hpp"
#include "bioloc/maps/octomap_reader.hpp"
#include "bioloc/maps/octomap_slicer.hpp"
#include "maps/octomap_terrain.hpp"

namespace bioloc {
namespace {

struct BundledMap {
  const char* file;
  double z_min, z_max;  // the band of docs/OCTOMAP.md, in the map's frame
  double floor;         // metres: the top of the floor voxels
  double min_share;     // measured share of matching cells, rounded down
};

class OctomapGroundBundled : public ::testing::TestWithParam<BundledMap> {};

TEST_P(OctomapGroundBundled, GroundSliceIsNearlyTheAbsoluteOne) {
  const BundledMap& m = GetParam();
  const OctomapTree tree = readOctomap(std::filesystem::path(BIOLOC_DATA_DIR) / "octomap" / m.file);
  const OccupancyGrid absolute = sliceOctomap(*tree, {m.z_min, m.z_max, 0.0});
  // The same band, measured from the floor: the fixed band minus the floor's height.
  OctomapSliceParams p{m.z_min - m.floor, m.z_max - m.floor, 0.0};
  p.z_reference = ZReference::Ground;
  const OccupancyGrid relative = sliceOctomap(*tree, p);
  const double share = test::matchingShare(absolute, relative);
  std::printf(
      "[ bundled  ] %s: band [%g, %g] m absolute vs [%g, %g] m above the ground: %.2f %% of %zu "
      "cells match\n",
      m.file, m.z_min, m.z_max, p.z_min, p.z_max, 100.0 * share, absolute.geometry().size());
  EXPECT_GE(share, m.min_share);
}

// The floor of the sample map is flat: the estimate's median lies on it, and most of the map
// has a ground estimate (`bioloc info` prints this range).
TEST(OctomapGroundRange, TheGroundOfTheSampleMapIsItsFloor) {
  const OctomapTree tree =
      readOctomap(std::filesystem::path(BIOLOC_DATA_DIR) / "octomap/geb079.bt");
  const GroundSurface ground = estimateOctomapGround(*tree);
  const GroundRange range = groundRange(ground);
  EXPECT_GT(range.cells, ground.height.cells.size() / 2);
  EXPECT_NEAR(range.median, 0.0, 0.041);  // the top of the floor voxels, at 0.08 m
  EXPECT_LE(range.min, range.p05);
  EXPECT_LE(range.p05, range.median);
  EXPECT_LE(range.median, range.p95);
  EXPECT_LE(range.p95, range.max);
}

INSTANTIATE_TEST_SUITE_P(Maps, OctomapGroundBundled,
                         ::testing::Values(BundledMap{"fr_079.bt", 0.2, 1.8, 0.0, 0.96},
                                           BundledMap{"fr_078_tidyup.bt", 0.2, 1.5, -0.3, 0.95},
                                           BundledMap{"geb079.bt", 0.16, 1.6, 0.0, 0.94}),
                         [](const auto& param_info) {
                           std::string name = param_info.param.file;
                           return name.substr(0, name.find('.'));
                         });

}  // namespace
}  // namespace bioloc
