#include "bioloc/maps/ros_map_io.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "bioloc/core/error.hpp"
#include "maps/map_test_support.hpp"

namespace bioloc {
namespace {

namespace fs = std::filesystem;
constexpr Occupancy O = Occupancy::Occupied;
constexpr Occupancy F = Occupancy::Free;
constexpr Occupancy U = Occupancy::Unknown;

std::string bytesOf(std::initializer_list<int> values) {
  std::string out;
  for (const int v : values) {
    out.push_back(static_cast<char>(v));
  }
  return out;
}

std::string yamlFor(const std::string& image, const std::string& extra = "") {
  return "image: " + image + "\nresolution: 0.5\norigin: [1.5, -2.0, 0.0]\n" + extra;
}

/// Writes name.yaml and the image beside it; returns the YAML path.
fs::path writeMap(const fs::path& dir, const std::string& name, const std::string& yaml,
                  const std::string& image_name, const std::string& image) {
  test::writeFile(dir / image_name, image);
  test::writeFile(dir / (name + ".yaml"), yaml);
  return dir / (name + ".yaml");
}

std::string loadError(const fs::path& yaml) {
  try {
    loadRosMap(yaml);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError for " << yaml;
  return {};
}

/// Grid rows from the top down, as an image lists them, for comparison with hand-made tables.
std::vector<std::vector<Occupancy>> topDownRows(const OccupancyGrid& grid) {
  std::vector<std::vector<Occupancy>> rows;
  for (int iy = grid.geometry().height - 1; iy >= 0; --iy) {
    rows.emplace_back();
    for (int ix = 0; ix < grid.geometry().width; ++ix) {
      rows.back().push_back(grid.at(ix, iy));
    }
  }
  return rows;
}

using Rows = std::vector<std::vector<Occupancy>>;

// Pixel values straddling the default thresholds; p = (255 - v) / 255:
// 0 -> 1, 254 -> .004, 205 -> .196 (not < .196), 255 -> 0, 100 -> .608, 80 -> .686,
// 166 -> .349, 50 -> .804, 206 -> .192, 89 -> .651, 90 -> .647.
const std::string kPixels = bytesOf({0, 254, 205, 255, 100, 80, 166, 50, 205, 206, 89, 90});
const Rows kTrinaryRows = {{O, F, U, F, U, O}, {U, O, U, F, O, U}};

TEST(RosMapIoTest, LoadsBinaryTrinaryMapWithTopRowFirst) {
  const auto dir = test::freshTestDir();
  const auto yaml = writeMap(dir, "map", yamlFor("map.pgm"), "map.pgm", "P5\n6 2\n255\n" + kPixels);
  const OccupancyGrid grid = loadRosMap(yaml);
  EXPECT_EQ(grid.geometry().width, 6);
  EXPECT_EQ(grid.geometry().height, 2);
  EXPECT_EQ(grid.geometry().resolution, 0.5);
  EXPECT_EQ(grid.geometry().origin_x, 1.5);
  EXPECT_EQ(grid.geometry().origin_y, -2.0);
  EXPECT_EQ(topDownRows(grid), kTrinaryRows);
  // The image's first pixel is the top-left corner of the map.
  EXPECT_EQ(grid.atWorld(1.5 + 0.25, -2.0 + 0.75), Occupancy::Occupied);
}

TEST(RosMapIoTest, AsciiImageGivesTheSameMap) {
  const auto dir = test::freshTestDir();
  const std::string p2 = "P2\n6 2\n255\n0 254 205 255 100 80\n166 50 205 206 89 90\n";
  const OccupancyGrid grid = loadRosMap(writeMap(dir, "map", yamlFor("map.pgm"), "map.pgm", p2));
  EXPECT_EQ(topDownRows(grid), kTrinaryRows);
}

TEST(RosMapIoTest, ScaleModeClassifiesLikeTrinary) {
  const auto dir = test::freshTestDir();
  const auto yaml = writeMap(dir, "map", yamlFor("map.pgm", "mode: scale\n"), "map.pgm",
                             "P5\n6 2\n255\n" + kPixels);
  EXPECT_EQ(topDownRows(loadRosMap(yaml)), kTrinaryRows);
}

TEST(RosMapIoTest, NegateMakesWhiteOccupied) {
  const auto dir = test::freshTestDir();
  const auto yaml = writeMap(dir, "map", yamlFor("map.pgm", "negate: 1\n"), "map.pgm",
                             "P5\n6 2\n255\n" + kPixels);
  // p = v / 255: 0 -> 0, 254 -> .996, 205 -> .804, 255 -> 1, 100 -> .392, 80 -> .314,
  // 166 -> .651, 50 -> .19608 (not < .196), 206 -> .808, 89 -> .349, 90 -> .353.
  const Rows expected = {{F, O, O, O, U, U}, {O, U, O, O, U, U}};
  EXPECT_EQ(topDownRows(loadRosMap(yaml)), expected);
}

TEST(RosMapIoTest, HonoursCustomThresholds) {
  const auto dir = test::freshTestDir();
  // p: 127 -> .502, 128 -> .498, 153 -> .4 (not < .4), 154 -> .396.
  const auto yaml =
      writeMap(dir, "map", yamlFor("map.pgm", "occupied_thresh: 0.5\nfree_thresh: 0.4\n"),
               "map.pgm", "P2 4 1 255 127 128 153 154");
  EXPECT_EQ(topDownRows(loadRosMap(yaml)), (Rows{{O, U, U, F}}));
}

TEST(RosMapIoTest, SixteenBitAndOtherMaxvalsAreRescaled) {
  const auto dir = test::freshTestDir();
  // 65535 -> 255 (free), 0 -> occupied, 205 * 257 -> 205 (unknown), 254 * 257 -> 254 (free).
  const std::string wide = "P5\n4 1\n65535\n" + bytesOf({0xFF, 0xFF, 0, 0, 0xCD, 0xCD, 0xFE, 0xFE});
  EXPECT_EQ(topDownRows(loadRosMap(writeMap(dir, "wide", yamlFor("wide.pgm"), "wide.pgm", wide))),
            (Rows{{F, O, U, F}}));
  // maxval 1: 1 is white (free), 0 black (occupied).
  EXPECT_EQ(topDownRows(loadRosMap(
                writeMap(dir, "bit", yamlFor("bit.pgm"), "bit.pgm", "P2\n3 2\n1\n1 0 1\n0 0 1\n"))),
            (Rows{{F, O, F}, {O, O, F}}));
  // maxval 15: 15 -> 255, 12 -> 204 (p = .2, unknown), 13 -> 221 (free), 5 -> 85 (occupied).
  EXPECT_EQ(topDownRows(loadRosMap(
                writeMap(dir, "nib", yamlFor("nib.pgm"), "nib.pgm", "P2 4 1 15 15 12 13 5"))),
            (Rows{{F, U, F, O}}));
}

TEST(RosMapIoTest, RawModeReadsPercentages) {
  const auto dir = test::freshTestDir();
  const auto yaml = writeMap(dir, "raw", yamlFor("raw.pgm", "mode: raw\n"), "raw.pgm",
                             "P2 8 1 255 0 19 20 65 66 100 101 255");
  EXPECT_EQ(topDownRows(loadRosMap(yaml)), (Rows{{F, F, U, U, O, O, U, U}}));
  const auto negated = writeMap(dir, "rawneg", yamlFor("rawneg.pgm", "mode: raw\nnegate: 1\n"),
                                "rawneg.pgm", "P2 3 1 255 255 155 0");
  EXPECT_EQ(topDownRows(loadRosMap(negated)), (Rows{{F, O, U}}));
}

TEST(RosMapIoTest, CommentsAbsoluteImagePathAndBooleanNegate) {
  const auto dir = test::freshTestDir();
  fs::create_directories(dir / "images");
  test::writeFile(dir / "images" / "m.pgm",
                  "P5\n# comment\n2 1\n# another\n255\n" + bytesOf({0, 255}));
  const std::string yaml = "# a map\nimage: " + (dir / "images" / "m.pgm").string() +
                           "  # absolute\nresolution: 0.05 # metres\norigin: [0, 0, 1e-10]\n"
                           "negate: false\nmode: trinary\nunknown_key: ignored\n";
  test::writeFile(dir / "m.yaml", yaml);
  EXPECT_EQ(topDownRows(loadRosMap(dir / "m.yaml")), (Rows{{O, F}}));
}

TEST(RosMapIoTest, LoadsTheBundledCorridorMap) {
  const OccupancyGrid grid = loadRosMap(fs::path(BIOLOC_DATA_DIR) / "test_maps" / "corridor.yaml");
  ASSERT_EQ(grid.geometry().width, 8);
  ASSERT_EQ(grid.geometry().height, 5);
  EXPECT_DOUBLE_EQ(grid.geometry().origin_x, -1.0);
  EXPECT_DOUBLE_EQ(grid.geometry().origin_y, 2.0);
  EXPECT_DOUBLE_EQ(grid.geometry().resolution, 0.1);
  for (int iy = 0; iy < 5; ++iy) {
    for (int ix = 0; ix < 8; ++ix) {
      const bool border = ix == 0 || iy == 0 || ix == 7 || iy == 4;
      // Image row r is grid row 4 - r (see data/test_maps/README.md).
      const bool extra_wall = ix == 6 && iy == 1;
      const bool unknown = (ix == 4 && iy == 3) || (ix == 1 && iy == 1);
      const Occupancy expected = border || extra_wall ? O : (unknown ? U : F);
      EXPECT_EQ(grid.at(ix, iy), expected) << ix << "," << iy;
    }
  }
}

TEST(RosMapIoTest, SaveThenLoadRoundTrips) {
  const auto dir = test::freshTestDir();
  const GridGeometry geometry{-12.345, 0.1 + 0.2, 0.05, 37, 23};
  const OccupancyGrid map = test::randomGrid(geometry, 0.2, 5);
  saveRosMap(map, dir / "saved.yaml");
  ASSERT_TRUE(fs::exists(dir / "saved.pgm"));
  const OccupancyGrid back = loadRosMap(dir / "saved.yaml");
  EXPECT_EQ(back.geometry().origin_x, geometry.origin_x);
  EXPECT_EQ(back.geometry().origin_y, geometry.origin_y);
  EXPECT_EQ(back.geometry().resolution, geometry.resolution);
  EXPECT_EQ(back.geometry().width, geometry.width);
  EXPECT_EQ(back.geometry().height, geometry.height);
  EXPECT_EQ(back.cells().cells, map.cells().cells);
}

TEST(RosMapIoTest, SavedFilesAreWhatMapServerExpects) {
  const auto dir = test::freshTestDir();
  const GridGeometry geometry{0.0, 0.0, 0.1, 9, 4};
  const OccupancyGrid map = test::randomGrid(geometry, 0.3, 9);
  saveRosMap(map, dir / "ros.yaml");
  const PgmImage image = readPgm(dir / "ros.pgm");
  ASSERT_EQ(image.width, 9);
  ASSERT_EQ(image.height, 4);
  EXPECT_EQ(image.maxval, 255);
  for (int iy = 0; iy < 4; ++iy) {
    for (int ix = 0; ix < 9; ++ix) {
      const int expected = map.at(ix, iy) == O ? 0 : (map.at(ix, iy) == F ? 254 : 205);
      EXPECT_EQ(image.at(ix, 3 - iy), expected);
    }
  }
  const RosMapMetadata meta = readRosMapMetadata(dir / "ros.yaml");
  EXPECT_EQ(meta.image, dir / "ros.pgm");
  EXPECT_FALSE(meta.negate);
  EXPECT_EQ(meta.occupied_thresh, 0.65);
  EXPECT_EQ(meta.free_thresh, 0.196);
  EXPECT_EQ(meta.mode, RosMapMode::Trinary);
}

TEST(RosMapIoTest, SaveHandlesAwkwardFileNames) {
  const auto dir = test::freshTestDir();
  const OccupancyGrid map = test::randomGrid({1.0, 2.0, 0.2, 3, 3}, 0.3, 3);
  const fs::path yaml = dir / "my \"odd\" map: #1.yaml";
  saveRosMap(map, yaml);
  EXPECT_EQ(loadRosMap(yaml).cells().cells, map.cells().cells);
}

TEST(RosMapIoTest, SaveRejectsEmptyMapsAndUnwritablePaths) {
  const auto dir = test::freshTestDir();
  EXPECT_THROW(saveRosMap(OccupancyGrid(), dir / "empty.yaml"), InputError);
  const OccupancyGrid map({0.0, 0.0, 1.0, 2, 2}, F);
  EXPECT_THROW(saveRosMap(map, dir / "absent" / "m.yaml"), OutputPathError);
  EXPECT_FALSE(std::filesystem::exists(dir / "absent"));
}

// ---- bad YAML -------------------------------------------------------------------------------

TEST(RosMapIoTest, MissingResolutionNamesFileAndKey) {
  const auto dir = test::freshTestDir();
  const auto yaml =
      writeMap(dir, "nores", "image: a.pgm\norigin: [0, 0, 0]\n", "a.pgm", "P2 1 1 255 0");
  const std::string message = loadError(yaml);
  EXPECT_NE(message.find("nores.yaml"), std::string::npos) << message;
  EXPECT_NE(message.find("missing key 'resolution'"), std::string::npos) << message;
}

TEST(RosMapIoTest, MissingImageFileNamesIt) {
  const auto dir = test::freshTestDir();
  test::writeFile(dir / "m.yaml", yamlFor("nowhere.pgm"));
  const std::string message = loadError(dir / "m.yaml");
  EXPECT_NE(message.find("nowhere.pgm"), std::string::npos) << message;
  EXPECT_NE(message.find("m.yaml:1:"), std::string::npos) << message;
}

TEST(RosMapIoTest, RejectsRotatedMaps) {
  const auto dir = test::freshTestDir();
  const auto yaml = writeMap(dir, "yaw", "image: a.pgm\nresolution: 0.1\norigin: [0, 0, 0.1]\n",
                             "a.pgm", "P2 1 1 255 0");
  const std::string message = loadError(yaml);
  EXPECT_NE(message.find("yaw.yaml:3:"), std::string::npos) << message;
  EXPECT_NE(message.find("rotated maps are not supported"), std::string::npos) << message;
}

TEST(RosMapIoTest, BadYamlValuesNameTheirLine) {
  const auto dir = test::freshTestDir();
  test::writeFile(dir / "a.pgm", "P2 1 1 255 0");
  const struct {
    std::string yaml;
    std::string where;
    std::string what;
  } cases[] = {
      {"image: a.pgm\nresolution: 0\norigin: [0, 0, 0]\n", ":2:", "must lie in [0.0001, 100]"},
      {"image: a.pgm\nresolution: -0.1\norigin: [0, 0, 0]\n", ":2:", "must lie in [0.0001, 100]"},
      {"image: a.pgm\nresolution: fine\norigin: [0, 0, 0]\n", ":2:", "number"},
      {"image: a.pgm\nresolution: .nan\norigin: [0, 0, 0]\n", ":2:", "finite"},
      {"image: a.pgm\nresolution: [1]\norigin: [0, 0, 0]\n", ":2:", "number"},
      {"image: a.pgm\nresolution: 1\norigin: [0, 0]\n", ":3:", "origin"},
      {"image: a.pgm\nresolution: 1\norigin: [0, x, 0]\n", ":3:", "origin y"},
      {"image: a.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: 2\n", ":4:", "negate"},
      {"image: a.pgm\nresolution: 1\norigin: [0, 0, 0]\nmode: fancy\n", ":4:", "mode"},
      {"image: a.pgm\nresolution: 1\norigin: [0, 0, 0]\nfree_thresh: 1.5\n", ":4:", "[0, 1]"},
      {"image: a.pgm\nresolution: 1\norigin: [0, 0, 0]\noccupied_thresh: 0.1\nfree_thresh: 0.2\n",
       ":5:", "free_thresh"},
      {"image: a.pgm\nresolution: 1\norigin: [0, 0, 0]\nbroken: [1, 2\n", ":", "invalid YAML"},
      {"image: ''\nresolution: 1\norigin: [0, 0, 0]\n", ":1:", "image"},
      {"resolution: 1\norigin: [0, 0, 0]\n", "", "missing key 'image'"},
      {"image: a.pgm\nresolution: 1\n", "", "missing key 'origin'"},
      {"- image\n- a.pgm\n", "", "mapping"},
      {"", "", "mapping"},
  };
  int index = 0;
  for (const auto& c : cases) {
    const std::string name = "bad" + std::to_string(index++);
    test::writeFile(dir / (name + ".yaml"), c.yaml);
    const std::string message = loadError(dir / (name + ".yaml"));
    EXPECT_NE(message.find(name + ".yaml" + c.where), std::string::npos) << message;
    EXPECT_NE(message.find(c.what), std::string::npos) << message;
  }
}

TEST(RosMapIoTest, MissingYamlFileNamesIt) {
  const std::string message = loadError(test::freshTestDir() / "ghost.yaml");
  EXPECT_NE(message.find("ghost.yaml"), std::string::npos) << message;
}

// ---- bad PGM --------------------------------------------------------------------------------

TEST(RosMapIoTest, BadImagesNameTheImageFileAndLine) {
  const auto dir = test::freshTestDir();
  const struct {
    std::string image;
    std::string where;
  } cases[] = {
      {"P5\n3 2\n255\n" + bytesOf({1, 2, 3, 4}), ""},        // truncated
      {"P5\n2 2\n255\n" + bytesOf({1, 2, 3, 4, 5, 6}), ""},  // too long
      {"P7\n2 2\n255\n" + bytesOf({1, 2, 3, 4}), ":1:"},     // bad magic
      {"P2\n2 2\n255\n1 2\n3 four\n", ":5:"},                // not a number
      {"P2\n2 2\n# comment\n100\n1 2\n\n3 101\n", ":7:"},    // above maxval
      {"P5\n2 1\n100\n" + bytesOf({1, 200}), ""},            // above maxval, binary
  };
  int index = 0;
  for (const auto& c : cases) {
    const std::string name = "img" + std::to_string(index++);
    const auto yaml = writeMap(dir, name, yamlFor(name + ".pgm"), name + ".pgm", c.image);
    const std::string message = loadError(yaml);
    EXPECT_NE(message.find(name + ".pgm" + c.where), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace bioloc
