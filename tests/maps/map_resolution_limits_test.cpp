// A map YAML's resolution and origin have documented bounds (kMinMapResolution ..
// kMaxMapResolution, |origin| <= kMaxMapOriginMagnitude): `resolution: 1e9` overflowed
// the pose cells' grid size and sent MCL to 1.5e11 m, `resolution: 1e-9` left the pose
// cells on one cell at the origin. A key given twice is an error at its second line.
#include <gtest/gtest.h>

#include <string>

#include "bioloc/core/error.hpp"
#include "bioloc/core/map_limits.hpp"
#include "bioloc/maps/ros_map_metadata.hpp"

namespace bioloc {
namespace {

// The InputError of parsing `yaml`, checked to be at `line` of "map.yaml".
std::string errorAt(const std::string& yaml, std::size_t line) {
  try {
    (void)parseRosMapMetadata(yaml, "map.yaml", ".");
    ADD_FAILURE() << "accepted:\n" << yaml;
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "map.yaml");
    EXPECT_EQ(e.line(), line) << e.what();
    return e.what();
  }
  return {};
}

std::string mapYaml(const std::string& resolution, const std::string& origin = "[0, 0, 0]") {
  return "image: m.pgm\nresolution: " + resolution + "\norigin: " + origin + "\n";
}

TEST(MapResolutionLimits, AGigametrePerCellIsRefusedAtItsLine) {
  const std::string what = errorAt(mapYaml("1e9"), 2);
  EXPECT_NE(what.find("'resolution' must lie in [0.0001, 100] m per cell"), std::string::npos)
      << what;
}

TEST(MapResolutionLimits, ANanometrePerCellIsRefusedAtItsLine) {
  const std::string what = errorAt(mapYaml("1e-9"), 2);
  EXPECT_NE(what.find("1e-9"), std::string::npos) << what;
}

TEST(MapResolutionLimits, TheBoundsThemselvesAreValid) {
  EXPECT_DOUBLE_EQ(parseRosMapMetadata(mapYaml("0.0001"), "map.yaml", ".").resolution, 1e-4);
  EXPECT_DOUBLE_EQ(parseRosMapMetadata(mapYaml("100"), "map.yaml", ".").resolution, 100.0);
  const RosMapMetadata utm =
      parseRosMapMetadata(mapYaml("0.05", "[412345.5, 5312345.25, 0]"), "map.yaml", ".");
  EXPECT_DOUBLE_EQ(utm.origin_y, 5312345.25);
}

TEST(MapResolutionLimits, AnAbsurdOriginIsRefusedAtItsLine) {
  const std::string what = errorAt(mapYaml("0.05", "[1e12, 0, 0]"), 3);
  EXPECT_NE(what.find("origin x must lie in"), std::string::npos) << what;
  errorAt(mapYaml("0.05", "[0, -2e8, 0]"), 3);
}

TEST(MapYamlDuplicateKeys, ASecondResolutionIsAnErrorAtItsLine) {
  const std::string what =
      errorAt("image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nresolution: 0.5\n", 4);
  EXPECT_NE(what.find("duplicate key 'resolution'"), std::string::npos) << what;
  EXPECT_NE(what.find("line 2"), std::string::npos) << what;
}

TEST(MapYamlDuplicateKeys, EvenAnIgnoredKeyMayNotRepeat) {
  errorAt("image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nfoo: 1\nfoo: 2\n", 5);
}

}  // namespace
}  // namespace bioloc
