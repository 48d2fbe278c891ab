// readPcd's own decoding of the three PCD encodings (ascii, binary, binary_compressed), with
// files written here byte by byte: a small LZF compressor, literal-only streams and hand-made
// streams with back-references, and corrupt streams that must fail with the file's name.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/cloud_io.hpp"
#include "frontend/formats_test_support.hpp"

namespace bioloc {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

// One field of a test cloud's point type.
struct Field {
  std::string name;
  char type;  // 'F', 'I' or 'U'
  int size;
  int count = 1;
};

// The bytes of a value (this machine's order, as PCL writes it).
template <typename T>
void appendBytes(std::string& out, T value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof value);
}

// A field element's value: the point's coordinate for x, y and z, else a filler that differs
// by point and element.
double elementValue(const Field& f, const Eigen::Vector3f& point, std::size_t index, int k) {
  if (f.name == "x") return point.x();
  if (f.name == "y") return point.y();
  if (f.name == "z") return point.z();
  return static_cast<double>((index * 7 + static_cast<std::size_t>(k)) % 100);
}

void appendElement(std::string& out, const Field& f, double value) {
  if (f.type == 'F') {
    f.size == 4 ? appendBytes(out, static_cast<float>(value)) : appendBytes(out, value);
  } else if (f.size == 1) {
    out.push_back(static_cast<char>(value));
  } else if (f.size == 2) {
    appendBytes(out, static_cast<std::int16_t>(value));
  } else if (f.size == 4) {
    appendBytes(out, static_cast<std::int32_t>(value));
  } else {
    appendBytes(out, static_cast<std::int64_t>(value));
  }
}

// A PCD header as PCL writes it (appended piece by piece: GCC 12 warns falsely about long
// chains of string +).
std::string header(const std::vector<Field>& fields, std::size_t points, const char* data) {
  const std::string n = std::to_string(points);
  std::string out = "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS";
  for (const Field& f : fields) out.append(" ").append(f.name);
  out.append("\nSIZE");
  for (const Field& f : fields) out.append(" ").append(std::to_string(f.size));
  out.append("\nTYPE");
  for (const Field& f : fields) out.append(" ").push_back(f.type);
  out.append("\nCOUNT");
  for (const Field& f : fields) out.append(" ").append(std::to_string(f.count));
  out.append("\nWIDTH ").append(n).append("\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS ");
  return out.append(n).append("\nDATA ").append(data).append("\n");
}

// The shortest text that reads back as the same value.
template <typename T>
std::string shortest(T value) {
  std::array<char, 32> text{};
  return {text.data(), std::to_chars(text.data(), text.data() + text.size(), value).ptr};
}

// A value as PCL's ascii writer prints it ("nan" for NaN); floats in their shortest text.
std::string asciiValue(const Field& f, double value) {
  if (std::isnan(value)) return "nan";
  if (f.type != 'F') return std::to_string(static_cast<long long>(value));
  return f.size == 4 ? shortest(static_cast<float>(value)) : shortest(value);
}

std::string asciiPcd(const std::vector<Field>& fields, const Cloud3D& cloud) {
  std::string out = header(fields, cloud.size(), "ascii");
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    std::string line;
    for (const Field& f : fields) {
      for (int k = 0; k < f.count; ++k) {
        if (!line.empty()) line.push_back(' ');
        line.append(asciiValue(f, elementValue(f, cloud[i], i, k)));
      }
    }
    out.append(line).push_back('\n');
  }
  return out;
}

// Packed point records, fields in order.
std::string binaryBody(const std::vector<Field>& fields, const Cloud3D& cloud) {
  std::string out;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    for (const Field& f : fields) {
      for (int k = 0; k < f.count; ++k) appendElement(out, f, elementValue(f, cloud[i], i, k));
    }
  }
  return out;
}

// Struct-of-arrays: each field's elements of all points together, fields in order.
std::string structOfArrays(const std::vector<Field>& fields, const Cloud3D& cloud) {
  std::string out;
  for (const Field& f : fields) {
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      for (int k = 0; k < f.count; ++k) appendElement(out, f, elementValue(f, cloud[i], i, k));
    }
  }
  return out;
}

void appendLiterals(std::string& out, std::string_view bytes) {
  for (std::size_t at = 0; at < bytes.size(); at += 32) {
    const std::string_view run = bytes.substr(at, 32);
    out.push_back(static_cast<char>(run.size() - 1));
    out.append(run);
  }
}

// A back-reference of 3 to 264 bytes, 1 to 8192 bytes back.
void appendBackReference(std::string& out, std::size_t length, std::size_t distance) {
  const std::size_t len = length - 2;
  const std::size_t off = distance - 1;
  const auto high = static_cast<char>(off >> 8);
  if (len < 7) {
    out.push_back(static_cast<char>((len << 5) | static_cast<std::size_t>(high)));
  } else {
    out.push_back(static_cast<char>((7U << 5) | static_cast<std::size_t>(high)));
    out.push_back(static_cast<char>(len - 7));
  }
  out.push_back(static_cast<char>(off & 0xff));
}

// Only literal runs: valid LZF that any decoder must copy through.
std::string literalOnlyLzf(std::string_view data) {
  std::string out;
  appendLiterals(out, data);
  return out;
}

// A greedy LZF compressor: at each byte, the longest match at the last place its first
// three bytes were seen (liblzf's idea, without its speed tricks).
std::string compressLzf(std::string_view data) {
  constexpr std::size_t kMaxLength = 264, kMaxDistance = 8192;
  std::unordered_map<std::uint32_t, std::size_t> last_seen;
  std::string out, literals;
  std::size_t i = 0;
  while (i < data.size()) {
    std::size_t length = 0;
    std::size_t distance = 0;
    if (i + 3 <= data.size()) {
      std::uint32_t key = 0;
      std::memcpy(&key, data.data() + i, 3);
      if (const auto it = last_seen.find(key);
          it != last_seen.end() && i - it->second <= kMaxDistance) {
        distance = i - it->second;
        const std::size_t limit = std::min(kMaxLength, data.size() - i);
        while (length < limit && data[it->second + length] == data[i + length]) ++length;
      }
      last_seen[key] = i;
    }
    if (length >= 3) {
      appendLiterals(out, literals);
      literals.clear();
      appendBackReference(out, length, distance);
      i += length;
    } else {
      literals.push_back(data[i++]);
    }
  }
  appendLiterals(out, literals);
  return out;
}

std::string compressedBody(std::string_view lzf, std::size_t uncompressed_size) {
  std::string out;
  appendBytes(out, static_cast<std::uint32_t>(lzf.size()));
  appendBytes(out, static_cast<std::uint32_t>(uncompressed_size));
  return out.append(lzf);
}

std::string compressedPcd(const std::vector<Field>& fields, const Cloud3D& cloud) {
  const std::string data = structOfArrays(fields, cloud);
  return header(fields, cloud.size(), "binary_compressed") +
         compressedBody(compressLzf(data), data.size());
}

// Bitwise-equal points (NaN equal to NaN).
void expectSameCloud(const Cloud3D& a, const Cloud3D& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (Eigen::Index k = 0; k < 3; ++k) {
      EXPECT_TRUE(test::sameFloat(a[i](k), b[i](k)))
          << "point " << i << " axis " << k << ": " << a[i](k) << " vs " << b[i](k);
    }
  }
}

// A cloud with NaN points, repeats (so LZF finds matches) and varied values.
Cloud3D testCloud(std::size_t n) {
  Cloud3D cloud;
  for (std::size_t i = 0; i < n; ++i) {
    const auto t = static_cast<float>(i);
    if (i % 17 == 5) {
      cloud.emplace_back(kNaN, kNaN, kNaN);
    } else {
      cloud.emplace_back(0.01f * t - 3.0f, std::sin(0.1f * t) * 12.5f,
                         i % 4 == 0 ? 1.0f / (t + 1.0f) : 0.25f * static_cast<float>(i % 8));
    }
  }
  return cloud;
}

Cloud3D readFile(const test::ScratchDir& dir, const std::string& name, const std::string& bytes) {
  test::writeBytes(dir.file(name), bytes);
  return readPcd(dir.file(name));
}

const std::vector<Field> kXyz = {{"x", 'F', 4}, {"y", 'F', 4}, {"z", 'F', 4}};

TEST(PcdDecoding, AllThreeEncodingsOfOneCloudGiveIdenticalPoints) {
  test::ScratchDir dir;
  const Cloud3D cloud = testCloud(700);
  // Extra fields before, between and after x, y and z, of several sizes and counts.
  const std::vector<Field> fields = {{"intensity", 'F', 4}, {"x", 'F', 4}, {"ring", 'U', 2},
                                     {"y", 'F', 4},         {"z", 'F', 4}, {"normal", 'F', 4, 3},
                                     {"label", 'I', 1, 2}};
  const Cloud3D ascii = readFile(dir, "a.pcd", asciiPcd(fields, cloud));
  const Cloud3D binary =
      readFile(dir, "b.pcd", header(fields, cloud.size(), "binary") + binaryBody(fields, cloud));
  const Cloud3D compressed = readFile(dir, "c.pcd", compressedPcd(fields, cloud));
  expectSameCloud(ascii, cloud);
  expectSameCloud(binary, cloud);
  expectSameCloud(compressed, cloud);
  // And as bioloc's own writer stores it.
  writePcd(dir.file("w.pcd"), cloud);
  expectSameCloud(readPcd(dir.file("w.pcd")), cloud);
}

TEST(PcdDecoding, DoubleCoordinatesReadTheSameInAllThreeEncodings) {
  test::ScratchDir dir;
  const Cloud3D cloud = testCloud(300);
  const std::vector<Field> fields = {
      {"x", 'F', 8}, {"rgb", 'U', 4}, {"y", 'F', 8}, {"z", 'F', 8}, {"t", 'F', 8, 2}};
  expectSameCloud(readFile(dir, "a.pcd", asciiPcd(fields, cloud)), cloud);
  expectSameCloud(
      readFile(dir, "b.pcd", header(fields, cloud.size(), "binary") + binaryBody(fields, cloud)),
      cloud);
  expectSameCloud(readFile(dir, "c.pcd", compressedPcd(fields, cloud)), cloud);
}

TEST(PcdDecoding, TestCompressorEmitsBackReferences) {
  // Otherwise the round trip above would only exercise literal runs.
  const std::string data = structOfArrays(kXyz, testCloud(700));
  // Literal runs alone take 33 bytes per 32: a tenth less needs many back-references.
  EXPECT_LT(compressLzf(data).size(), data.size() * 9 / 10);
}

TEST(PcdDecoding, LiteralOnlyLzfStreamReads) {
  test::ScratchDir dir;
  const Cloud3D cloud = testCloud(100);
  const std::string data = structOfArrays(kXyz, cloud);
  const std::string body = compressedBody(literalOnlyLzf(data), data.size());
  expectSameCloud(readFile(dir, "lit.pcd", header(kXyz, cloud.size(), "binary_compressed") + body),
                  cloud);
}

TEST(PcdDecoding, HandMadeBackReferencesRepeatAndOverlap) {
  // Four points (1, 1, 2): the x block as a literal float and overlapping short copies, the y
  // block as one long copy of the x block, the z block as a literal and an overlapping long
  // copy (with the extra length byte).
  const std::string lzf = std::string("\x03\x00\x00\x80\x3f", 5)    // 1.0f
                          + "\xc0\x03"                              // 8 bytes, 4 back
                          + "\x40\x03"                              // 4 bytes, 4 back
                          + "\xe0\x07\x0f"                          // 7 + 7 + 2 = 16, 16 back
                          + std::string("\x03\x00\x00\x00\x40", 5)  // 2.0f
                          + "\xe0\x03\x03";                         // 7 + 3 + 2 = 12, 4 back
  test::ScratchDir dir;
  const Cloud3D cloud =
      readFile(dir, "hand.pcd", header(kXyz, 4, "binary_compressed") + compressedBody(lzf, 48));
  expectSameCloud(cloud, Cloud3D(4, Eigen::Vector3f(1.0f, 1.0f, 2.0f)));
}

TEST(PcdDecoding, FarBackReferencesUseTheControlBytesHighBits) {
  // 1000 points with y equal to x: the y block copies the x block from 4000 bytes back, an
  // offset above 255, in copies of the longest length (264 bytes).
  Cloud3D cloud;
  for (int i = 0; i < 1000; ++i) {
    const float v = 0.5f * static_cast<float>(i) - 7.0f;
    cloud.emplace_back(v, v, static_cast<float>(i % 13));
  }
  const std::string data = structOfArrays(kXyz, cloud);
  const std::size_t block = 4000;
  std::string lzf;
  appendLiterals(lzf, std::string_view(data).substr(0, block));
  for (std::size_t done = 0; done < block;) {
    const std::size_t length = std::min<std::size_t>(264, block - done);
    appendBackReference(lzf, length, block);
    done += length;
  }
  appendLiterals(lzf, std::string_view(data).substr(2 * block));
  ASSERT_EQ(static_cast<unsigned char>(lzf[33 * 125]), 0xefU);  // 7 << 5 | (3999 >> 8)
  test::ScratchDir dir;
  expectSameCloud(
      readFile(dir, "far.pcd",
               header(kXyz, cloud.size(), "binary_compressed") + compressedBody(lzf, data.size())),
      cloud);
}

TEST(PcdDecoding, AsciiCoordinatesOfAnyTypeAndSize) {
  test::ScratchDir dir;
  const std::string pcd =
      "FIELDS rgb x y z normal\nSIZE 4 1 2 8 4\nTYPE U I U I F\nCOUNT 1 1 1 1 3\nWIDTH 3\n"
      "DATA ascii\n"
      "4278190080 -5 65535 123456789012 0.1 0.2 0.3\n"
      "0 nan 7 -8 1 2 3\n"
      "1 +3 0 0 nan nan nan\n";
  expectSameCloud(readFile(dir, "types.pcd", pcd),
                  {{-5.0f, 65535.0f, 123456789012.0f}, {kNaN, 7.0f, -8.0f}, {3.0f, 0.0f, 0.0f}});
}

TEST(PcdDecoding, AsciiNumbersBeyondFloatRangeReadAsInfinite) {
  test::ScratchDir dir;
  const std::string pcd =
      "FIELDS x y z\nSIZE 8 8 8\nTYPE F F F\nWIDTH 2\nDATA ascii\n"
      "1e300 -1e300 1e-300\n"
      "inf -inf 0.1\r\n";  // CRLF line ends are read too
  expectSameCloud(readFile(dir, "far.pcd", pcd), {{kInf, -kInf, 0.0f}, {kInf, -kInf, 0.1f}});
}

TEST(PcdDecoding, BadAsciiLinesNameTheFileAndLine) {
  test::ScratchDir dir;
  // 6 header lines; a point takes 1 + 1 + 1 + 3 = 6 values.
  const std::string head =
      "FIELDS x y z normal\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 3\nWIDTH 2\nDATA ascii\n";
  struct Bad {
    const char* name;
    std::string body;
    std::size_t line;
  };
  const Bad bad[] = {
      {"few.pcd", "1 2 3 4 5 6\n1 2 3 4 5\n", 8},
      {"many.pcd", "1 2 3 4 5 6 7\n1 2 3 4 5 6\n", 7},
      {"word.pcd", "1 2 3 4 5 6\n\n1 2 3 4 five 6\n", 9},
      {"comma.pcd", "1,2 3 4 5 6 7\n1 2 3 4 5 6\n", 7},
      {"hex.pcd", "0x1 2 3 4 5 6\n1 2 3 4 5 6\n", 7},
      {"extra.pcd", "1 2 3 4 5 6\n1 2 3 4 5 6\n1 2 3 4 5 6\n", 9},
      {"short.pcd", "1 2 3 4 5 6\n", 7},
      {"none.pcd", "", 6},
  };
  for (const Bad& b : bad) {
    test::writeBytes(dir.file(b.name), head + b.body);
    test::expectInputError([&] { readPcd(dir.file(b.name)); }, dir.file(b.name), b.line);
  }
}

// Reading the file fails with an InputError naming it (line 0) that gives `reason`.
void expectRefusedFor(const std::filesystem::path& path, const std::string& reason) {
  test::expectInputError([&] { readPcd(path); }, path, 0);
  try {
    readPcd(path);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
  }
}

TEST(PcdDecoding, CorruptCompressedStreamsNameTheFile) {
  const std::string head = header(kXyz, 2, "binary_compressed");  // 24 bytes unpacked
  const std::string floats = structOfArrays(kXyz, {{1, 2, 3}, {4, 5, 6}});
  const std::string valid = literalOnlyLzf(floats);
  const std::string one_float = std::string("\x03\x00\x00\x80\x3f", 5);  // 1.0f
  struct Bad {
    const char* name;
    std::string body;
    const char* reason;
  };
  const Bad bad[] = {
      {"first_is_reference.pcd", compressedBody(std::string("\x20\x00", 2) + valid, 24),
       "refers 1 bytes back at output byte 0"},
      {"reference_before_start.pcd", compressedBody(one_float + "\x20\x04" + valid, 24),
       "refers 5 bytes back at output byte 4"},
      {"far_reference_before_start.pcd", compressedBody(one_float + std::string("\x21\x00", 2), 24),
       "refers 257 bytes back"},
      {"literal_overrun.pcd", compressedBody(valid + std::string("\x00\x01", 2), 24),
       "more than the header's 24 bytes"},
      {"reference_overrun.pcd",
       compressedBody(literalOnlyLzf(floats.substr(0, 20)) + "\x60\x03", 24),
       "more than the header's 24 bytes"},
      {"literal_truncated.pcd", compressedBody(valid.substr(0, 20), 24),
       "ends inside a literal run"},
      {"reference_offset_missing.pcd",
       compressedBody(literalOnlyLzf(floats.substr(0, 8)) + "\x40", 24),
       "ends inside a back-reference"},
      {"reference_length_missing.pcd",
       compressedBody(literalOnlyLzf(floats.substr(0, 8)) + "\xe0", 24),
       "ends inside a back-reference"},
      {"stream_ends_early.pcd", compressedBody(literalOnlyLzf(floats.substr(0, 23)), 24),
       "unpacks to 23 bytes"},
      {"wrong_uncompressed_size.pcd", compressedBody(valid, 25), "unpacks to 25 bytes"},
      {"zero_compressed_size.pcd", compressedBody("", 24) + valid, "truncated"},
      {"compressed_size_past_end.pcd", compressedBody(valid, 24).substr(0, 20), "truncated"},
      {"sizes_truncated.pcd", std::string("\x19\x00\x00\x00\x18\x00", 6), "truncated"},
      {"no_sizes.pcd", "", "truncated"},
  };
  test::ScratchDir dir;
  for (const Bad& b : bad) {
    test::writeBytes(dir.file(b.name), head + b.body);
    expectRefusedFor(dir.file(b.name), b.reason);
  }
  // The valid stream reads, so the cases above fail for their own reason.
  expectSameCloud(readFile(dir, "valid.pcd", head + compressedBody(valid, 24)),
                  {{1, 2, 3}, {4, 5, 6}});
}

TEST(PcdDecoding, CompressedSizesTheStreamCannotHoldAreRefused) {
  // A million points promised by a 3-byte stream: refused before any allocation for them.
  test::ScratchDir dir;
  const std::string pcd = header(kXyz, 1'000'000, "binary_compressed") +
                          compressedBody(std::string("\x00\x00\xe0", 3), 12'000'000);
  test::writeBytes(dir.file("bomb.pcd"), pcd);
  expectRefusedFor(dir.file("bomb.pcd"), "cannot unpack to 12000000");
}

TEST(PcdDecoding, CompressedIntegerCoordinatesAreRefusedLikeBinaryOnes) {
  test::ScratchDir dir;
  const std::vector<Field> fields = {{"x", 'I', 4}, {"y", 'I', 4}, {"z", 'I', 4}};
  const std::string data = structOfArrays(fields, {{1, 2, 3}});
  test::writeBytes(dir.file("int.pcd"), header(fields, 1, "binary_compressed") +
                                            compressedBody(literalOnlyLzf(data), data.size()));
  test::expectInputError([&] { readPcd(dir.file("int.pcd")); }, dir.file("int.pcd"), 0);
}

TEST(PcdDecoding, EmptyCompressedCloudReads) {
  test::ScratchDir dir;
  EXPECT_TRUE(readFile(dir, "none.pcd", header(kXyz, 0, "binary_compressed")).empty());
}

TEST(PcdDecoding, ImplausiblyLargePointRecordsAreRefused) {
  // points * point_bytes beyond any real cloud: a corrupt header, refused at its DATA line
  // (the product would otherwise come near overflowing).
  test::ScratchDir dir;
  test::writeBytes(dir.file("huge.pcd"),
                   "FIELDS x y z h\nSIZE 4 4 4 8\nTYPE F F F F\nCOUNT 1 1 1 268435456\n"
                   "WIDTH 268435456\nDATA binary\n");
  test::expectInputError([&] { readPcd(dir.file("huge.pcd")); }, dir.file("huge.pcd"), 6);
}

}  // namespace
}  // namespace bioloc
