// The likelihood fields measure distances to the obstacles' surface (field_from_surfaces):
// on the bundled campus, whose buildings are filled, a field from every occupied cell is
// flat inside them, and both methods track markedly worse (docs/MCL.md, "Filled
// obstacles"). Both defaults use the surface; amcl_literal keeps AMCL's field.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "bioloc/core/localizer_config.hpp"
#include "bioloc/core/mcl/mcl_params.hpp"
#include "bioloc/frontend/case_directory.hpp"
#include "bioloc/frontend/localization_run.hpp"
#include "bioloc/frontend/tum_io.hpp"
#include "bioloc/maps/map_loader.hpp"

namespace bioloc {
namespace {

const CaseDirectory kCampus{std::filesystem::path(BIOLOC_DATA_DIR) / "sim-campus-tracking"};

double meanError(LocalizationMethod method, bool from_surfaces) {
  const Trajectory truth = readTum(kCampus.groundTruth());
  LocalizationRunOptions options;
  options.method = method;
  options.config = localizationPreset("default");
  options.config.posecell.field.from_surfaces = from_surfaces;
  options.config.mcl.field_from_surfaces = from_surfaces;
  options.initial_pose = truth.front().pose;
  options.initial_sigma = {0.3, 0.2};
  options.config.mcl.seed = 1;
  options.config.posecell.network.seed = 1;
  const Trajectory estimate =
      runLocalization(loadMap(kCampus.mapYaml()), kCampus.runLog(), options).trajectory;
  EXPECT_EQ(estimate.size(), truth.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < estimate.size() && i < truth.size(); ++i) {
    sum += std::hypot(estimate[i].pose.x - truth[i].pose.x, estimate[i].pose.y - truth[i].pose.y);
  }
  return sum / static_cast<double>(estimate.size());
}

TEST(SurfaceField, IsTheDefaultOfBothMethodsButNotOfAmclLiteral) {
  EXPECT_TRUE(localizationPreset("default").posecell.field.from_surfaces);
  EXPECT_TRUE(localizationPreset("default").mcl.field_from_surfaces);
  EXPECT_FALSE(mclPreset("amcl_literal").field_from_surfaces);
}

// Measured: pose cells 0.060 m against 0.102 m, MCL 0.094 m against 0.162 m (seed 1).
TEST(SurfaceField, BothMethodsTrackTheFilledCampusBetterOnTheSurface) {
  for (const LocalizationMethod method : {LocalizationMethod::PoseCell, LocalizationMethod::Mcl}) {
    const double surface = meanError(method, true);
    const double whole = meanError(method, false);
    EXPECT_LT(surface, 0.8 * whole) << methodName(method);
  }
}

}  // namespace
}  // namespace bioloc
