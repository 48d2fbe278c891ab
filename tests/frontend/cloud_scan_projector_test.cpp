#include "bioloc/frontend/cloud_scan_projector.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "bioloc/core/error.hpp"

namespace bioloc {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string checkError(const CloudProjectionParams& params) {
  try {
    checkProjection(params);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(CheckProjection, AcceptsTheDefaults) { EXPECT_EQ(checkError(CloudProjectionParams{}), ""); }

TEST(CheckProjection, NamesEachBadOption) {
  CloudProjectionParams mount;
  mount.mount.pitch = kNaN;
  EXPECT_NE(checkError(mount).find("mount"), std::string::npos);
  CloudProjectionParams band;
  band.z_min = 2.0;
  band.z_max = 1.0;
  EXPECT_NE(checkError(band).find("height band"), std::string::npos);
  CloudProjectionParams voxel;
  voxel.voxel_size = -0.1;
  EXPECT_NE(checkError(voxel).find("voxel"), std::string::npos);
  CloudProjectionParams beams;
  beams.binning.beams = 0;
  EXPECT_NE(checkError(beams).find("beam"), std::string::npos);
}

TEST(CloudScanProjector, RejectsBadOptionsAtConstruction) {
  CloudProjectionParams params;
  params.binning.range_max = -1.0;
  EXPECT_THROW(CloudScanProjector{params}, ConfigError);
}

TEST(CloudScanProjector, ProjectsAsProjectCloudAndStampsTheScan) {
  CloudProjectionParams params;
  params.binning.beams = 8;
  const Cloud3D cloud = {
      {2.0F, 0.0F, 0.5F}, {0.0F, 3.0F, 0.5F}, {1.0F, 1.0F, 5.0F}, {std::nanf(""), 0.0F, 0.5F}};
  CloudScanProjector projector(params);
  const LaserScan scan = projector.project(cloud, 12.5);
  ProjectionStats stats;
  const LaserScan direct = projectCloud(cloud, params, &stats);
  EXPECT_DOUBLE_EQ(scan.stamp, 12.5);
  ASSERT_EQ(scan.ranges.size(), direct.ranges.size());
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    if (std::isnan(direct.ranges[i])) {
      EXPECT_TRUE(std::isnan(scan.ranges[i])) << i;
    } else {
      EXPECT_EQ(scan.ranges[i], direct.ranges[i]) << i;
    }
  }
  EXPECT_EQ(projector.lastStats().non_finite, 1U);
  EXPECT_EQ(projector.lastStats().outside_band, 1U);
  EXPECT_EQ(projector.lastStats().filled_beams, stats.filled_beams);
  EXPECT_EQ(stats.filled_beams, 2U);
}

}  // namespace
}  // namespace bioloc
