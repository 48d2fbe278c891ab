// The pose-cell geometry refuses maps and cell sizes whose network would be absurd, with
// the sizes in the message, before any int conversion: a map YAML with `resolution: 1e9`
// used to fail with "grid of -2147483648 x ...". And a bad Gaussian prior is an error, as
// in MCL, instead of a silent global start.
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "bioloc/core/error.hpp"
#include "bioloc/core/posecell/pose_cell_geometry.hpp"
#include "bioloc/core/posecell/pose_cell_localizer.hpp"

namespace bioloc {
namespace {

using posecell::PoseCellGeometry;

GridGeometry mapGrid(int cells, double resolution) {
  GridGeometry g;
  g.resolution = resolution;
  g.width = g.height = cells;
  return g;
}

TEST(PoseCellMapLimits, AGigametrePerCellMapIsAClearError) {
  try {
    (void)PoseCellGeometry::covering(mapGrid(150, 1e9), 0.1, 0.0872664626);
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("resolution"), std::string::npos) << what;
    EXPECT_EQ(what.find("-2147483648"), std::string::npos) << what;
  }
}

TEST(PoseCellMapLimits, AHugeNetworkIsAResourceLimitNamingTheSizes) {
  // 10000 x 10000 cells of 100 m: 1000 km a side, 10^7 x 10^7 pose cells of 0.1 m.
  try {
    (void)PoseCellGeometry::covering(mapGrid(10000, 100.0), 0.1, 0.0872664626);
    ADD_FAILURE() << "accepted";
  } catch (const ResourceLimitError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("10000000 x 10000000 x 72 cells"), std::string::npos) << what;
    EXPECT_NE(what.find("cell_size_xy 0.1 m"), std::string::npos) << what;
  }
}

TEST(PoseCellMapLimits, ManyHeadingBinsAreNamedAsSuch) {
  // cell_size_theta 1e-6: 6.3 million heading bins on a 10 m x 10 m map.
  try {
    (void)PoseCellGeometry::covering(mapGrid(200, 0.05), 0.1, 1e-6);
    ADD_FAILURE() << "accepted";
  } catch (const ResourceLimitError& e) {
    EXPECT_NE(std::string(e.what()).find("100 x 100 x 6283185 cells"), std::string::npos)
        << e.what();
  }
}

TEST(PoseCellMapLimits, OrdinaryMapsAreUnchanged) {
  const PoseCellGeometry g = PoseCellGeometry::covering(mapGrid(300, 0.05), 0.1, 0.0872664626);
  EXPECT_EQ(g.nx, 150);
  EXPECT_EQ(g.ny, 150);
  EXPECT_EQ(g.ntheta, 72);
}

// A 4 m x 4 m free room at 0.05 m.
struct Room {
  LikelihoodGrid field{Grid2D<float>(mapGrid(80, 0.05), 0.5f), 0.1f};
  Grid2D<std::uint8_t> free_mask{mapGrid(80, 0.05), 1};
};

TEST(PoseCellPrior, NonFiniteMeanIsAnErrorNotAGlobalStart) {
  const Room room;
  PoseCellLocalizer localizer(room.field, room.field, room.free_mask, PoseCellParams{});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  try {
    localizer.initializeGaussian({nan, 0.0, 0.0}, 0.3, 0.2);
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("initial pose (nan, 0, 0)"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(localizer.activeCellCount(), 0u) << "the network must be left untouched";
}

TEST(PoseCellPrior, NegativeOrNonFiniteSigmaIsAnError) {
  const Room room;
  PoseCellLocalizer localizer(room.field, room.field, room.free_mask, PoseCellParams{});
  EXPECT_THROW(localizer.initializeGaussian({2.0, 2.0, 0.0}, -1.0, 0.2), ConfigError);
  EXPECT_THROW(
      localizer.initializeGaussian({2.0, 2.0, 0.0}, 0.3, std::numeric_limits<double>::infinity()),
      ConfigError);
  EXPECT_EQ(localizer.activeCellCount(), 0u);
  EXPECT_NO_THROW(localizer.initializeGaussian({2.0, 2.0, 0.0}, 0.0, 0.0));  // zero is valid
}

}  // namespace
}  // namespace bioloc
