#include "bioloc/frontend/cloud_io.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "bioloc/core/error.hpp"
#include "frontend/formats_test_support.hpp"

namespace bioloc {
namespace {

// The bytes of a value as a binary PCD stores it (this machine's order, as PCL writes it).
template <typename T>
void appendBytes(std::string& out, const T v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// Little-endian float32 bytes, built by hand (independent of the writer under test).
std::string floatBytes(std::initializer_list<float> values) {
  std::string out;
  for (const float v : values) {
    std::uint32_t bits = 0;
    std::memcpy(&bits, &v, sizeof(bits));
    for (int shift = 0; shift < 32; shift += 8) out.push_back(static_cast<char>(bits >> shift));
  }
  return out;
}

void expectSameCloud(const Cloud3D& a, const Cloud3D& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_TRUE(test::sameFloat(a[i](k), b[i](k))) << "point " << i << " axis " << k;
    }
  }
}

TEST(CloudIo, KittiRecordsAreXYZIntensity) {
  test::ScratchDir dir;
  test::writeBytes(dir.file("0.bin"), floatBytes({1.5f, -2.25f, 0.125f, 0.9f,  //
                                                  3.0f, 4.0f, -5.0f, 0.1f}));
  const Cloud3D cloud = readKittiBin(dir.file("0.bin"));
  expectSameCloud(cloud, {{1.5f, -2.25f, 0.125f}, {3.0f, 4.0f, -5.0f}});
  test::writeBytes(dir.file("empty.bin"), "");
  EXPECT_TRUE(readKittiBin(dir.file("empty.bin")).empty());
}

TEST(CloudIo, KittiRoundTripKeepsEveryBitAndNaN) {
  test::ScratchDir dir;
  const Cloud3D cloud = {{0.1f, 0.2f, 0.3f}, {kNaN, 1.0f, -1.0f}, {1e30f, -1e-30f, 0.0f}};
  writeKittiBin(dir.file("a.bin"), cloud);
  EXPECT_EQ(test::readBytes(dir.file("a.bin")).size(), 48u);
  expectSameCloud(readKittiBin(dir.file("a.bin")), cloud);
}

TEST(CloudIo, KittiFilesOfAnotherSizeAreRejected) {
  test::ScratchDir dir;
  test::writeBytes(dir.file("cut.bin"), floatBytes({1, 2, 3, 4, 5}).substr(0, 17));
  test::expectInputError([&] { readKittiBin(dir.file("cut.bin")); }, dir.file("cut.bin"), 0);
  test::expectInputError([&] { readKittiBin(dir.file("absent.bin")); }, dir.file("absent.bin"), 0);
  test::expectInputError([&] { readKittiBin(dir.path()); }, dir.path(), 0);
}

TEST(CloudIo, AsciiPcdWithExtraFieldsGivesXYZ) {
  test::ScratchDir dir;
  test::writeBytes(dir.file("a.pcd"),
                   "# .PCD v0.7 - Point Cloud Data file format\n"
                   "VERSION 0.7\nFIELDS intensity x y z\nSIZE 4 4 4 4\nTYPE F F F F\n"
                   "COUNT 1 1 1 1\nWIDTH 3\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\n"
                   "DATA ascii\n"
                   "7 1.5 2.5 -0.5\n8 nan nan nan\n9 -3 0 10\n");
  expectSameCloud(readPcd(dir.file("a.pcd")),
                  {{1.5f, 2.5f, -0.5f}, {kNaN, kNaN, kNaN}, {-3.0f, 0.0f, 10.0f}});
}

TEST(CloudIo, BinaryPcdWrittenByHandReads) {
  test::ScratchDir dir;
  test::writeBytes(dir.file("b.pcd"),
                   "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                   "WIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA binary\n" +
                       floatBytes({0.25f, -0.5f, 4.0f, 10.0f, 20.0f, 30.0f}));
  expectSameCloud(readPcd(dir.file("b.pcd")), {{0.25f, -0.5f, 4.0f}, {10.0f, 20.0f, 30.0f}});
}

TEST(CloudIo, BinaryPcdIsDecodedByFieldOffsetsAndSizes) {
  // Doubles for x y z after a 4-byte field: offsets and sizes come from the header, not
  // from PCL (whose binary reader crashed on a fuzzed file).
  test::ScratchDir dir;
  std::string body;
  for (int i = 0; i < 3; ++i) {
    appendBytes(body, static_cast<float>(100 + i));  // intensity
    appendBytes(body, 0.5 + i);
    appendBytes(body, -1.25 * i);
    appendBytes(body, 1e3 + i);
  }
  test::writeBytes(dir.file("wide.pcd"),
                   "VERSION 0.7\nFIELDS intensity x y z\nSIZE 4 8 8 8\nTYPE F F F F\n"
                   "COUNT 1 1 1 1\nWIDTH 3\nHEIGHT 1\nPOINTS 3\nDATA binary\n" +
                       body);
  const Cloud3D cloud = readPcd(dir.file("wide.pcd"));
  ASSERT_EQ(cloud.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_FLOAT_EQ(cloud[static_cast<std::size_t>(i)].x(), 0.5f + static_cast<float>(i));
    EXPECT_FLOAT_EQ(cloud[static_cast<std::size_t>(i)].y(), -1.25f * static_cast<float>(i));
    EXPECT_FLOAT_EQ(cloud[static_cast<std::size_t>(i)].z(), 1e3f + static_cast<float>(i));
  }
  // Integer coordinates are not decoded: a clear error, not a guess.
  test::writeBytes(dir.file("int.pcd"),
                   "FIELDS x y z\nSIZE 4 4 4\nTYPE I I I\nCOUNT 1 1 1\nWIDTH 1\n"
                   "DATA binary\n" +
                       std::string(12, '\0'));
  test::expectInputError([&] { readPcd(dir.file("int.pcd")); }, dir.file("int.pcd"), 0);
}

TEST(CloudIo, BinaryPcdDoublesBeyondFloatRangeReadAsInfinite) {
  // Not as whatever an undefined cast gives: a non-finite point, which the projection skips.
  test::ScratchDir dir;
  std::string body;
  for (const double v : {1e300, -1e300, 2.0}) appendBytes(body, v);
  test::writeBytes(dir.file("huge.pcd"),
                   "FIELDS x y z\nSIZE 8 8 8\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\nHEIGHT 1\n"
                   "POINTS 1\nDATA binary\n" +
                       body);
  const Cloud3D far = readPcd(dir.file("huge.pcd"));
  ASSERT_EQ(far.size(), 1u);
  EXPECT_EQ(far[0].x(), std::numeric_limits<float>::infinity());
  EXPECT_EQ(far[0].y(), -std::numeric_limits<float>::infinity());
  EXPECT_EQ(far[0].z(), 2.0f);
}

TEST(CloudIo, PcdWithoutPointsIsAnEmptyCloud) {
  test::ScratchDir dir;
  test::writeBytes(dir.file("none.pcd"),
                   "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 0\nHEIGHT 1\nDATA binary\n");
  EXPECT_TRUE(readPcd(dir.file("none.pcd")).empty());
}

TEST(CloudIo, PcdRoundTrip) {
  test::ScratchDir dir;
  Cloud3D cloud;
  for (int i = 0; i < 1000; ++i) {
    cloud.emplace_back(0.01f * static_cast<float>(i), -0.5f * static_cast<float>(i % 7),
                       i % 13 == 0 ? kNaN : 1.0f / static_cast<float>(i + 1));
  }
  writePcd(dir.file("c.pcd"), cloud);
  expectSameCloud(readPcd(dir.file("c.pcd")), cloud);
  EXPECT_THROW(writePcd(dir.file("e.pcd"), {}), std::invalid_argument);
}

TEST(CloudIo, BadPcdFilesNameTheFile) {
  test::ScratchDir dir;
  const std::string header3 =
      "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT 1\n"
      "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\n";
  struct Bad {
    const char* name;
    std::string bytes;
    std::size_t line;
  };
  const Bad bad[] = {
      {"garbage.pcd", "this is not a point cloud\n", 1},  // PCL itself crashes on this one
      {"empty.pcd", "", 0},
      {"nofields.pcd",
       "VERSION 0.7\nFIELDS a b c\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\nHEIGHT 1\n"
       "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1\nDATA ascii\n1 2 3\n",
       0},
      {"size3.pcd", "FIELDS x y z\nSIZE 4 3 4\n", 2},
      {"mismatch.pcd",
       "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nHEIGHT 1\nPOINTS 3\nDATA ascii\n", 7},
      {"fewtypes.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F\nWIDTH 0\nDATA ascii\n", 5},
      {"nodata.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 0\n", 4},
      {"short_binary.pcd", header3 + "DATA binary\n" + floatBytes({1, 2, 3, 4}), 0},
      {"short_ascii.pcd", header3 + "DATA ascii\n1 2 3\n4 5 6\n", 12},
      {"long_ascii.pcd", header3 + "DATA ascii\n1 2 3\n4 5 6\n7 8 9\n1 1 1\n", 14},
      {"text_in_ascii.pcd", header3 + "DATA ascii\n1 2 3\n4 five 6\n7 8 9\n", 12},
      {"two_values.pcd", header3 + "DATA ascii\n1 2 3\n4 5\n7 8 9\n", 12},
      // Binary bytes in a header comment: PCL's parser crashed on this (found by fuzzing).
      {"binary_comment.pcd",
       std::string("# .PCD v0.7 \xa4u?\xfb\xcb\x05\n") + header3 + "DATA binary\n" +
           floatBytes({1, 2, 3, 4, 5, 6, 7, 8, 9}),
       1},
  };
  for (const Bad& b : bad) {
    test::writeBytes(dir.file(b.name), b.bytes);
    test::expectInputError([&] { readPcd(dir.file(b.name)); }, dir.file(b.name), b.line);
  }
  test::expectInputError([&] { readPcd(dir.file("absent.pcd")); }, dir.file("absent.pcd"), 0);
}

TEST(CloudIo, ReadCloudChoosesTheReaderByExtension) {
  test::ScratchDir dir;
  const Cloud3D cloud = {{1.0f, 2.0f, 3.0f}, {-1.0f, 0.5f, 0.25f}};
  writeKittiBin(dir.file("a.bin"), cloud);
  writePcd(dir.file("a.pcd"), cloud);
  test::writeBytes(dir.file("a.dat"), "1 2 3\n-1 0.5 0.25\n");
  expectSameCloud(readCloud(dir.file("a.bin")), cloud);
  expectSameCloud(readCloud(dir.file("a.pcd")), cloud);
  expectSameCloud(readCloud(dir.file("a.dat")), cloud);
  test::writeBytes(dir.file("two.dat"), "NODE 0 0 0 0 0 0\n1 2 3\nNODE 1 0 0 0 0 0\n4 5 6\n");
  test::expectInputError([&] { readCloud(dir.file("two.dat")); }, dir.file("two.dat"), 0);
  test::writeBytes(dir.file("a.ply"), "ply\n");
  test::expectInputError([&] { readCloud(dir.file("a.ply")); }, dir.file("a.ply"), 0);
}

}  // namespace
}  // namespace bioloc
