#include "bioloc/maps/pgm_io.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "bioloc/core/error.hpp"
#include "maps/map_test_support.hpp"

namespace bioloc {
namespace {

using Samples = std::vector<std::uint16_t>;

std::string bytesOf(std::initializer_list<int> values) {
  std::string out;
  for (const int v : values) {
    out.push_back(static_cast<char>(v));
  }
  return out;
}

/// The message of the InputError that parsing throws; fails the test when nothing is thrown.
std::string parseError(const std::string& bytes) {
  try {
    parsePgm(bytes, "img.pgm");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError for: " << bytes;
  return {};
}

TEST(PgmIoTest, ReadsBinaryEightBit) {
  const PgmImage image = parsePgm("P5\n3 2\n255\n" + bytesOf({0, 1, 2, 253, 254, 255}), "a");
  EXPECT_EQ(image.width, 3);
  EXPECT_EQ(image.height, 2);
  EXPECT_EQ(image.maxval, 255);
  EXPECT_EQ(image.samples, (Samples{0, 1, 2, 253, 254, 255}));
  EXPECT_EQ(image.at(2, 0), 2);
  EXPECT_EQ(image.at(0, 1), 253);
}

TEST(PgmIoTest, RasterBytesThatLookLikeWhitespaceAreData) {
  // Exactly one whitespace byte separates maxval from the raster; the rest is pixel data.
  const PgmImage image = parsePgm("P5 2 2 255\n" + bytesOf({'\n', ' ', '#', '\t'}), "a");
  EXPECT_EQ(image.samples, (Samples{'\n', ' ', '#', '\t'}));
}

TEST(PgmIoTest, ReadsBinarySixteenBitBigEndian) {
  const PgmImage image = parsePgm("P5\n2 1\n65535\n" + bytesOf({0x12, 0x34, 0xFF, 0xFE}), "a");
  EXPECT_EQ(image.maxval, 65535);
  EXPECT_EQ(image.samples, (Samples{0x1234, 0xFFFE}));
}

TEST(PgmIoTest, ReadsAsciiWithCommentsAndAnyWhitespace) {
  const std::string text =
      "P2 # plain\n# a comment line\n3\t# width\r\n2\n#maxval next\n15\n"
      "0 1\t15\r\n  7\n\n8 # inline comment in the raster\n9\n";
  const PgmImage image = parsePgm(text, "a");
  EXPECT_EQ(image.width, 3);
  EXPECT_EQ(image.height, 2);
  EXPECT_EQ(image.maxval, 15);
  EXPECT_EQ(image.samples, (Samples{0, 1, 15, 7, 8, 9}));
}

TEST(PgmIoTest, CommentInTheHeaderOfABinaryImage) {
  const PgmImage image =
      parsePgm("P5\n# made by hand\n2 # w\n1\n255# ends at the newline\n" + bytesOf({7, 9}), "a");
  EXPECT_EQ(image.samples, (Samples{7, 9}));
}

TEST(PgmIoTest, RescalesToEightBit) {
  PgmImage image;
  image.width = 6;
  image.height = 1;
  image.maxval = 1000;
  image.samples = {0, 1, 2, 500, 999, 1000};
  for (int x = 0; x < image.width; ++x) {
    const double exact = image.at(x, 0) * 255.0 / 1000.0;
    EXPECT_EQ(image.at8(x, 0), static_cast<int>(std::lround(exact))) << x;
  }
  image.maxval = 255;
  image.samples = {0, 17, 128, 200, 254, 255};
  for (int x = 0; x < image.width; ++x) {
    EXPECT_EQ(image.at8(x, 0), image.at(x, 0));
  }
}

TEST(PgmIoTest, WriteThenReadRoundTrips) {
  const auto dir = test::freshTestDir();
  for (const int maxval : {1, 255, 256, 4095, 65535}) {
    PgmImage image;
    image.width = 5;
    image.height = 3;
    image.maxval = maxval;
    for (int i = 0; i < 15; ++i) {
      image.samples.push_back(static_cast<std::uint16_t>(i * 7919 % (maxval + 1)));
    }
    const auto path = dir / ("img" + std::to_string(maxval) + ".pgm");
    writePgm(image, path);
    const PgmImage back = readPgm(path);
    EXPECT_EQ(back.width, image.width);
    EXPECT_EQ(back.height, image.height);
    EXPECT_EQ(back.maxval, image.maxval);
    EXPECT_EQ(back.samples, image.samples) << maxval;
  }
}

TEST(PgmIoTest, WriteRejectsInconsistentImages) {
  const auto dir = test::freshTestDir();
  PgmImage image;
  image.width = 2;
  image.height = 2;
  image.samples = {1, 2, 3};
  EXPECT_THROW(writePgm(image, dir / "a.pgm"), InputError);
  image.samples = {1, 2, 3, 256};
  EXPECT_THROW(writePgm(image, dir / "a.pgm"), InputError);
  EXPECT_THROW(writePgm(PgmImage{}, dir / "a.pgm"), InputError);
  image.samples = {1, 2, 3, 4};
  EXPECT_THROW(writePgm(image, dir / "no_such_dir" / "a.pgm"), OutputPathError);
}

TEST(PgmIoTest, RejectsBadMagic) {
  for (const std::string bytes : {"", "P", "P6\n1 1\n255\n\x01", "P3\n1 1\n255\n1", "\x89PNG"}) {
    const std::string message = parseError(bytes);
    EXPECT_NE(message.find("img.pgm:1:"), std::string::npos) << message;
    EXPECT_NE(message.find("magic"), std::string::npos) << message;
  }
}

TEST(PgmIoTest, RejectsBadHeaderFieldsWithTheirLine) {
  EXPECT_NE(parseError("P5\n0 3\n255\n").find("img.pgm:2:"), std::string::npos);
  EXPECT_NE(parseError("P2\n3 0\n255\n").find("img.pgm:2:"), std::string::npos);
  EXPECT_NE(parseError("P5\n1 1\n\n0\n\x01").find("img.pgm:4:"), std::string::npos);
  EXPECT_NE(parseError("P5\n1 1\n65536\n\x01\x01").find("img.pgm:3:"), std::string::npos);
  EXPECT_NE(parseError("P2\n-1 1\n255\n0").find("img.pgm:2:"), std::string::npos);
  EXPECT_NE(parseError("P2\n1x 1\n255\n0").find("img.pgm:2:"), std::string::npos);
  EXPECT_NE(parseError("P53 1\n255\n0").find("img.pgm:1:"), std::string::npos);
  EXPECT_NE(parseError("P5\n4294967296 1\n255\n").find("too large"), std::string::npos);
  EXPECT_NE(parseError("P5\n3 2\n").find("img.pgm:3:"), std::string::npos);
}

TEST(PgmIoTest, RejectsImpossibleSizesWithoutAllocating) {
  const std::string message = parseError("P5\n2000000000 2000000000\n255\n\x01");
  EXPECT_NE(message.find("truncated"), std::string::npos) << message;
}

TEST(PgmIoTest, RejectsTruncatedBinaryRaster) {
  EXPECT_NE(parseError("P5\n3 2\n255\n" + bytesOf({1, 2, 3, 4, 5})).find("truncated"),
            std::string::npos);
  EXPECT_NE(parseError("P5\n2 1\n65535\n" + bytesOf({1, 2, 3})).find("truncated"),
            std::string::npos);
  EXPECT_NE(parseError("P5\n2 1\n255").find("img.pgm"), std::string::npos);
}

TEST(PgmIoTest, RejectsBinaryRasterLongerThanTheHeaderSays) {
  const std::string message = parseError("P5\n2 1\n255\n" + bytesOf({1, 2, 3}));
  EXPECT_NE(message.find("img.pgm"), std::string::npos) << message;
  EXPECT_NE(message.find("1 bytes after"), std::string::npos) << message;
}

TEST(PgmIoTest, RejectsBinarySamplesAboveMaxval) {
  const std::string message = parseError("P5\n3 1\n100\n" + bytesOf({100, 101, 0}));
  EXPECT_NE(message.find("img.pgm"), std::string::npos) << message;
  EXPECT_NE(message.find("101"), std::string::npos) << message;
  EXPECT_NE(parseError("P5\n1 1\n1000\n" + bytesOf({0x03, 0xE9})).find("1001"), std::string::npos);
}

TEST(PgmIoTest, RejectsAsciiErrorsAtTheirLine) {
  EXPECT_NE(parseError("P2\n2 2\n255\n1 2\n3 x\n").find("img.pgm:5:"), std::string::npos);
  EXPECT_NE(parseError("P2\n2 2\n255\n1 2\n3 4.5\n").find("img.pgm:5:"), std::string::npos);
  EXPECT_NE(parseError("P2\n2 2\n255\n1 2\n3 -4\n").find("img.pgm:5:"), std::string::npos);
  EXPECT_NE(parseError("P2\n2 2\n9\n1\n\n10 2 3\n").find("img.pgm:6:"), std::string::npos);
  const std::string too_few = parseError("P2\n2 2\n255\n1 2\n3\n");
  EXPECT_NE(too_few.find("truncated"), std::string::npos) << too_few;
  const std::string too_many = parseError("P2\n2 2\n255\n1 2\n3 4\n5\n");
  EXPECT_NE(too_many.find("img.pgm:6:"), std::string::npos) << too_many;
}

TEST(PgmIoTest, MissingFileNamesThePath) {
  try {
    readPgm(test::freshTestDir() / "absent.pgm");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("absent.pgm"), std::string::npos);
  }
}

}  // namespace
}  // namespace bioloc
