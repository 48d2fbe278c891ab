#include "bioloc/core/viewcells/view_cell_params.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "bioloc/core/error.hpp"

namespace bioloc {
namespace {

TEST(ViewCellParams, DefaultsAreValid) { EXPECT_NO_THROW(validate(ViewCellParams{})); }

struct BadCase {
  std::string field;
  std::function<void(ViewCellParams&)> spoil;
};

TEST(ViewCellParams, ValidationRejectsEachBadField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<BadCase> cases = {
      {"voxel_size", [](ViewCellParams& p) { p.voxel_size = 0.0; }},
      {"voxel_size", [&](ViewCellParams& p) { p.voxel_size = nan; }},
      {"break_distance", [](ViewCellParams& p) { p.break_distance = -0.1; }},
      {"break_range_fraction", [&](ViewCellParams& p) { p.break_range_fraction = nan; }},
      {"refine_max_arm_residual", [](ViewCellParams& p) { p.refine_max_arm_residual = -1.0; }},
      {"curvature_neighbours", [](ViewCellParams& p) { p.curvature_neighbours = 0; }},
      {"corner_curvature_min", [](ViewCellParams& p) { p.corner_curvature_min = -0.1; }},
      {"corner_curvature_min", [](ViewCellParams& p) { p.corner_curvature_min = 0.6; }},
      {"corner_suppression_radius", [](ViewCellParams& p) { p.corner_suppression_radius = -1; }},
      {"corner_suppression_radius", [&](ViewCellParams& p) { p.corner_suppression_radius = inf; }},
      {"min_corners", [](ViewCellParams& p) { p.min_corners = 2; }},
      {"max_corners", [](ViewCellParams& p) { p.max_corners = p.min_corners - 1; }},
      {"max_corners", [](ViewCellParams& p) { p.max_corners = 100000; }},
      {"candidates", [](ViewCellParams& p) { p.candidates = 0; }},
      {"inlier_distance", [](ViewCellParams& p) { p.inlier_distance = 0.0; }},
      {"inlier_distance", [&](ViewCellParams& p) { p.inlier_distance = nan; }},
      {"min_inliers", [](ViewCellParams& p) { p.min_inliers = 2; }},
      {"min_inlier_ratio", [](ViewCellParams& p) { p.min_inlier_ratio = 0.0; }},
      {"min_inlier_ratio", [](ViewCellParams& p) { p.min_inlier_ratio = 1.5; }},
      {"ransac_iterations", [](ViewCellParams& p) { p.ransac_iterations = 0; }},
      {"ransac_confidence", [](ViewCellParams& p) { p.ransac_confidence = 1.0; }},
      {"ransac_confidence", [](ViewCellParams& p) { p.ransac_confidence = 0.0; }},
      {"pair_distance_tolerance", [](ViewCellParams& p) { p.pair_distance_tolerance = 0.0; }},
      {"min_pair_distance", [](ViewCellParams& p) { p.min_pair_distance = -0.1; }},
      {"signature_max_distance", [](ViewCellParams& p) { p.signature_max_distance = 0.0; }},
      {"signature_max_distance", [&](ViewCellParams& p) { p.signature_max_distance = inf; }},
      {"signature_count_weight", [](ViewCellParams& p) { p.signature_count_weight = -1.0; }},
      {"registration_spacing", [](ViewCellParams& p) { p.registration_spacing = -1.0; }},
      {"registration_turn", [&](ViewCellParams& p) { p.registration_turn = nan; }},
      {"register_min_confidence", [](ViewCellParams& p) { p.register_min_confidence = 1.1; }},
      {"injection_energy", [](ViewCellParams& p) { p.injection_energy = -0.1; }},
      {"inject_below_confidence", [&](ViewCellParams& p) { p.inject_below_confidence = nan; }},
      {"inject_below_fit", [](ViewCellParams& p) { p.inject_below_fit = 1.5; }},
      {"max_injections", [](ViewCellParams& p) { p.max_injections = 0; }},
      {"known_hypothesis_distance", [](ViewCellParams& p) { p.known_hypothesis_distance = -1; }},
      {"known_hypothesis_angle", [&](ViewCellParams& p) { p.known_hypothesis_angle = nan; }},
  };
  for (const BadCase& c : cases) {
    ViewCellParams params;
    c.spoil(params);
    try {
      validate(params);
      ADD_FAILURE() << c.field << ": accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(c.field), std::string::npos)
          << c.field << ": " << e.what();
    }
  }
}

TEST(ViewCellParams, BoundaryValuesAreAccepted) {
  ViewCellParams p;
  p.min_corners = 3;
  p.min_inliers = 3;
  p.max_corners = 3;
  p.min_inlier_ratio = 1.0;
  p.min_pair_distance = 0.0;
  p.registration_spacing = 0.0;
  p.registration_turn = 0.0;
  p.inject_below_confidence = 1.0;
  p.injection_energy = 0.0;
  EXPECT_NO_THROW(validate(p));
}

}  // namespace
}  // namespace bioloc
