// Every parameter of the three config structs has a documented range (docs/PARAMETERS.md,
// "Valid ranges"); validate() names the offending key as `section.key` and the range.
// The values that used to pass: an excitation sigma of 1000 m (15 scans/s), pose cells of
// 1 mm (out of memory) and 1e-6 rad (a misleading "grid too large").
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "bioloc/core/mcl/mcl_params.hpp"
#include "bioloc/core/parameter_range.hpp"
#include "bioloc/core/posecell/pose_cell_params.hpp"
#include "bioloc/core/viewcells/view_cell_params.hpp"

namespace bioloc {
namespace {

// validate(params) must throw a ParameterError naming `key` and showing `range`.
template <typename Params, typename Validate>
void expectRangeError(const Params& params, Validate validate_fn, const std::string& key,
                      const std::string& range) {
  try {
    validate_fn(params);
    ADD_FAILURE() << key << ": accepted";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.key(), key) << e.what();
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(key + " = ", 0), 0u) << what;
    EXPECT_NE(what.find(range), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "one line: " << what;
  }
}

void validatePoseCells(const PoseCellParams& p) { validate(p); }
void validateViewCells(const ViewCellParams& p) { validate(p); }

TEST(ParameterRanges, ExcitationSigmaOfAKilometreIsRefused) {
  PoseCellParams p;
  p.excitation_sigma_xy = 1000.0;
  expectRangeError(p, validatePoseCells, "posecell.excitation_sigma_xy", "[0, 2] m");
}

TEST(ParameterRanges, MillimetrePoseCellsAreRefused) {
  PoseCellParams p;
  p.cell_size_xy = 0.001;
  expectRangeError(p, validatePoseCells, "posecell.cell_size_xy", "[0.02, 10] m");
}

TEST(ParameterRanges, MicroradianHeadingCellsAreRefusedByName) {
  PoseCellParams p;
  p.cell_size_theta = 1e-6;
  expectRangeError(p, validatePoseCells, "posecell.cell_size_theta", "[0.01, 1.5707963267948966]");
}

TEST(ParameterRanges, OtherPoseCellBoundsNameTheirKey) {
  PoseCellParams p;
  p.inhibition_coefficient = 2.0;
  expectRangeError(p, validatePoseCells, "posecell.inhibition_coefficient", "[0, 1]");
  p = {};
  p.init_samples = 100'000'000;
  expectRangeError(p, validatePoseCells, "posecell.init_samples", "[1, 10000000]");
  p = {};
  p.max_active_cells = 5;
  expectRangeError(p, validatePoseCells, "posecell.max_active_cells", "(or 0: no cap)");
  p = {};
  p.global_start_floor = 1.0;
  expectRangeError(p, validatePoseCells, "posecell.global_start_floor", "[0, 1)");
  p = {};
  p.global_start_search_above = std::size_t{1} << 35;
  expectRangeError(p, validatePoseCells, "posecell.global_start_search_above", "[0, 17179869184]");
  p = {};
  p.refinement_gate_theta = std::numeric_limits<double>::quiet_NaN();
  expectRangeError(p, validatePoseCells, "posecell.refinement_gate_theta", "[0, 3.14");
}

TEST(ParameterRanges, MclBoundsNameTheirKey) {
  MclParams p;
  p.alpha3 = 50.0;
  expectRangeError(p, validateMclParams, "mcl.alpha3", "[0, 10]");
  p = {};
  p.kld_z = -1.0;
  expectRangeError(p, validateMclParams, "mcl.kld_z", "(0, 10]");
  p = {};
  p.sigma_hit = 1e6;
  expectRangeError(p, validateMclParams, "mcl.sigma_hit", "(0, 10] m");
  p = {};
  p.max_particles = kMaxParticles + 1;
  expectRangeError(p, validateMclParams, "mcl.max_particles", "[1, 10000000]");
}

TEST(ParameterRanges, ViewCellBoundsNameTheirKey) {
  ViewCellParams p;
  p.voxel_size = 50.0;
  expectRangeError(p, validateViewCells, "viewcells.voxel_size", "(0, 1] m");
  p = {};
  p.ransac_iterations = 10'000'000;
  expectRangeError(p, validateViewCells, "viewcells.ransac_iterations", "[1, 1000000]");
}

TEST(ParameterRanges, DefaultsAndPresetsAreValid) {
  EXPECT_NO_THROW(validate(PoseCellParams{}));
  EXPECT_NO_THROW(validate(poseCellPreset("paper")));
  EXPECT_NO_THROW(validate(ViewCellParams{}));
  for (const std::string_view name : mclPresetNames()) {
    EXPECT_NO_THROW(validateMclParams(mclPreset(name))) << name;
  }
}

TEST(ParameterRanges, RangeTextShowsOpenAndClosedEnds) {
  EXPECT_EQ((ParameterRange{0.0, 1.0}).text(), "[0, 1]");
  EXPECT_EQ((ParameterRange{0.0, 1000.0, true}).text(), "(0, 1000]");
  EXPECT_EQ((ParameterRange{0.0, 1.0, true, true}).text(), "(0, 1)");
  EXPECT_FALSE((ParameterRange{0.0, 1.0, true}).contains(0.0));
  EXPECT_TRUE((ParameterRange{0.0, 1.0}).contains(0.0));
  EXPECT_FALSE((ParameterRange{0.0, 1.0}).contains(std::numeric_limits<double>::infinity()));
}

}  // namespace
}  // namespace bioloc
