#include "bioloc/frontend/localization_config.hpp"

#include <gtest/gtest.h>

#include "formats_test_support.hpp"

namespace bioloc {
namespace {

LocalizationConfig roundTrip(const LocalizationConfig& c, const test::ScratchDir& tmp) {
  test::writeBytes(tmp.file("c.yaml"), configToYaml(c));
  LocalizationConfig back = localizationPreset("default");
  applyConfigYaml(tmp.file("c.yaml"), back);
  return back;
}

TEST(LocalizationConfig, EveryFieldSurvivesTheYamlRoundTrip) {
  test::ScratchDir tmp;
  LocalizationConfig c;
  c.posecell.network.cell_size_xy = 0.123456789012345;
  c.posecell.network.observation_gamma = 17.5;
  c.posecell.network.refinement = false;
  c.posecell.network.max_beams = 33;
  c.posecell.observation = PoseCellObservation::OccupancyMax;
  c.posecell.gate = {0.05, 0.01};
  c.posecell.field = {0.15, 1.5};
  c.mcl.alpha3 = 0.07;
  c.mcl.max_particles = 12345;
  c.mcl.sensor_model = MclSensorModel::AmclCube;
  c.mcl.seed = 99;
  const LocalizationConfig back = roundTrip(c, tmp);
  EXPECT_EQ(configToYaml(back), configToYaml(c));
  EXPECT_DOUBLE_EQ(back.posecell.network.cell_size_xy, 0.123456789012345);
  EXPECT_EQ(back.posecell.observation, PoseCellObservation::OccupancyMax);
  EXPECT_EQ(back.mcl.sensor_model, MclSensorModel::AmclCube);
  EXPECT_EQ(back.mcl.max_particles, 12345u);
  EXPECT_DOUBLE_EQ(back.posecell.gate.min_distance, 0.05);
}

TEST(LocalizationConfig, PartialFilesChangeOnlyWhatTheyName) {
  test::ScratchDir tmp;
  test::writeBytes(tmp.file("p.yaml"), "posecell:\n  observation_gamma: 3\n");
  LocalizationConfig c;
  applyConfigYaml(tmp.file("p.yaml"), c);
  EXPECT_DOUBLE_EQ(c.posecell.network.observation_gamma, 3.0);
  const LocalizationConfig d;
  EXPECT_EQ(c.mcl.max_particles, d.mcl.max_particles);
  EXPECT_DOUBLE_EQ(c.posecell.network.cell_size_xy, d.posecell.network.cell_size_xy);
  test::writeBytes(tmp.file("empty.yaml"), "");
  EXPECT_NO_THROW(applyConfigYaml(tmp.file("empty.yaml"), c));
}

TEST(LocalizationConfig, ViewCellSectionIsReadWrittenAndChecked) {
  test::ScratchDir tmp;
  LocalizationConfig c;
  c.posecell.viewcells.injection_energy = 0.375;
  c.posecell.viewcells.max_corners = 17;
  c.posecell.viewcells.register_during_localization = true;
  const LocalizationConfig back = roundTrip(c, tmp);
  EXPECT_DOUBLE_EQ(back.posecell.viewcells.injection_energy, 0.375);
  EXPECT_EQ(back.posecell.viewcells.max_corners, 17u);
  EXPECT_TRUE(back.posecell.viewcells.register_during_localization);
  EXPECT_EQ(configToYaml(back), configToYaml(c));

  const auto path = tmp.file("v.yaml");
  test::writeBytes(path, "viewcells:\n  enabled: false\n");
  LocalizationConfig off;
  applyConfigYaml(path, off);
  EXPECT_FALSE(off.posecell.viewcells.enabled);
  test::writeBytes(path, "viewcells:\n  inlier_distance: 0.1\n  corners: 3\n");
  test::expectInputError(
      [&] {
        LocalizationConfig bad;
        applyConfigYaml(path, bad);
      },
      path, 3);
  test::writeBytes(path, "viewcells:\n  inlier_distance: -1\n");
  EXPECT_THROW(
      {
        LocalizationConfig bad;
        applyConfigYaml(path, bad);
      },
      InputError);
}

TEST(LocalizationConfig, PresetsDiffer) {
  const LocalizationConfig paper = localizationPreset("paper");
  EXPECT_FALSE(paper.posecell.network.refinement);
  EXPECT_EQ(paper.posecell.observation, PoseCellObservation::OccupancyMax);
  const LocalizationConfig aug = localizationPreset("augmented");
  EXPECT_GT(aug.mcl.recovery_alpha_fast, 0.0);
  EXPECT_THROW(localizationPreset("nonsense"), ConfigError);
}

TEST(LocalizationConfig, BadFilesNameTheFileAndLine) {
  test::ScratchDir tmp;
  const auto path = tmp.file("bad.yaml");
  test::writeBytes(path, "mcl:\n  alpha1: 0.1\n  alpha9: 0.2\n");
  test::expectInputError(
      [&] {
        LocalizationConfig c;
        applyConfigYaml(path, c);
      },
      path, 3);
  test::writeBytes(path, "posecell:\n  refinement: maybe\n");
  test::expectInputError(
      [&] {
        LocalizationConfig c;
        applyConfigYaml(path, c);
      },
      path, 2);
  test::writeBytes(path, "posecell:\n  observation: sonar\n");
  test::expectInputError(
      [&] {
        LocalizationConfig c;
        applyConfigYaml(path, c);
      },
      path, 2);
  test::writeBytes(path, "particles:\n  n: 1\n");
  test::expectInputError(
      [&] {
        LocalizationConfig c;
        applyConfigYaml(path, c);
      },
      path, 1);
  test::writeBytes(path, "mcl:\n  max_particles: -5\n");
  test::expectInputError(
      [&] {
        LocalizationConfig c;
        applyConfigYaml(path, c);
      },
      path, 2);
  // A complex key ("? ...") is not a parameter name: an error at its line, not a crash
  // (found by fuzzing).
  test::writeBytes(path, "posecell:\n  cell_size_xy: 0.1\n? [a, b]\n: 3\n");
  test::expectInputError(
      [&] {
        LocalizationConfig c;
        applyConfigYaml(path, c);
      },
      path, 3);
  test::writeBytes(path, "posecell:\n  ? {a: 1}\n  : 2\n");
  test::expectInputError(
      [&] {
        LocalizationConfig c;
        applyConfigYaml(path, c);
      },
      path, 2);
  test::writeBytes(path, "mcl: [1, 2\n");
  EXPECT_THROW(
      {
        LocalizationConfig c;
        applyConfigYaml(path, c);
      },
      InputError);
  // In range per field but invalid together: reported for the file as a whole.
  test::writeBytes(path, "mcl:\n  min_particles: 5000\n  max_particles: 100\n");
  test::expectInputError(
      [&] {
        LocalizationConfig c;
        applyConfigYaml(path, c);
      },
      path, 0);
}

}  // namespace
}  // namespace bioloc
