// readLandmarksFile / writeLandmarksFile: exact round trips, the documented layout, and one
// test per class of bad input, each naming the file and the line.

#include "bioloc/frontend/landmarks/landmarks_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "frontend/formats_test_support.hpp"

namespace bioloc {
namespace {

using test::expectInputError;
using test::readBytes;
using test::ScratchDir;
using test::writeBytes;

std::vector<StoredViewCell> randomCells(std::size_t count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> xy(-300.0, 300.0);
  std::uniform_real_distribution<double> yaw(-std::numbers::pi, std::numbers::pi);
  std::uniform_real_distribution<float> corner(-40.0f, 40.0f);
  std::uniform_int_distribution<int> corners(0, 40);
  std::vector<StoredViewCell> cells;
  for (std::size_t i = 0; i < count; ++i) {
    StoredViewCell cell;
    cell.id = 3 * i + 7;
    cell.pose = {xy(rng), xy(rng), yaw(rng)};
    const int n = corners(rng);
    for (int j = 0; j < n; ++j) cell.landmark.corners.emplace_back(corner(rng), corner(rng));
    cells.push_back(cell);
  }
  return cells;
}

void expectSameCells(const std::vector<StoredViewCell>& a, const std::vector<StoredViewCell>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].id, b[i].id);
    EXPECT_EQ(a[i].pose.x, b[i].pose.x) << i;  // exact: shortest round-trip printing
    EXPECT_EQ(a[i].pose.y, b[i].pose.y) << i;
    EXPECT_EQ(a[i].pose.theta, b[i].pose.theta) << i;
    ASSERT_EQ(a[i].landmark.corners.size(), b[i].landmark.corners.size()) << i;
    for (std::size_t j = 0; j < a[i].landmark.corners.size(); ++j) {
      EXPECT_EQ(a[i].landmark.corners[j], b[i].landmark.corners[j]) << i << " " << j;
    }
  }
}

TEST(LandmarksFile, RoundTripIsExactPlainAndGzip) {
  std::vector<StoredViewCell> cells = randomCells(200, 5);
  cells.push_back({1, {0.0, -0.0, std::numbers::pi}, {}});  // theta at the wrap-around
  cells.push_back({2, {1e-300, -1e300, -std::numbers::pi + 1e-15}, {{{1e-30f, -3e38f}}}});
  const float tiny = std::numeric_limits<float>::denorm_min();
  cells.push_back({4, {0.1, 0.2, 0.3}, {{{tiny, -tiny}}}});
  ScratchDir dir;
  for (const char* name : {"cells.landmarks", "cells.landmarks.gz"}) {
    const auto path = dir.file(name);
    writeLandmarksFile(path, cells, "mapping pass over run.log\nsecond comment line");
    EXPECT_FALSE(std::filesystem::exists(dir.file(std::string(name) + ".tmp")));
    expectSameCells(readLandmarksFile(path), cells);
  }
}

TEST(LandmarksFile, EmptySetRoundTrips) {
  ScratchDir dir;
  const auto path = dir.file("empty.landmarks");
  writeLandmarksFile(path, {}, "");
  EXPECT_EQ(readBytes(path), "bioloc-landmarks 1\ncells 0\n");
  EXPECT_TRUE(readLandmarksFile(path).empty());
}

TEST(LandmarksFile, WritesTheDocumentedLayout) {
  ScratchDir dir;
  const auto path = dir.file("layout.landmarks");
  writeLandmarksFile(
      path,
      {{12, {1.5, -2.25, 0.5}, {{{0.5f, 1.0f}, {-2.0f, 0.125f}}}}, {13, {3.0, 4.0, -1.0}, {}}},
      "map maze");
  EXPECT_EQ(readBytes(path),
            "bioloc-landmarks 1\n"
            "# map maze\n"
            "cells 2\n"
            "cell 12 1.5 -2.25 0.5 2\n"
            "c 0.5 1\n"
            "c -2 0.125\n"
            "cell 13 3 4 -1 0\n");
}

TEST(LandmarksFile, ReadsCommentsBlankLinesCrlfAndNormalizesTheta) {
  ScratchDir dir;
  const auto path = dir.file("hand.landmarks");
  writeBytes(path,
             "bioloc-landmarks 1\r\n"
             "# written by hand\r\n"
             "\r\n"
             "cells 1\r\n"
             "  cell 0 1 2 7 1   \r\n"
             "# a comment inside a cell\r\n"
             "c\t+1e-1 -2\r\n");
  const auto cells = readLandmarksFile(path);
  ASSERT_EQ(cells.size(), 1u);
  EXPECT_DOUBLE_EQ(cells[0].pose.theta, normalizeAngle(7.0));
  ASSERT_EQ(cells[0].landmark.corners.size(), 1u);
  EXPECT_EQ(cells[0].landmark.corners[0], Eigen::Vector2f(0.1f, -2.0f));
}

struct BadFile {
  const char* name;
  const char* text;
  std::size_t line;  // the line the error must name (0: the file as a whole)
};

void PrintTo(const BadFile& value, std::ostream* os) { *os << value.name; }

class LandmarksFileBadInput : public testing::TestWithParam<BadFile> {};

TEST_P(LandmarksFileBadInput, ThrowsInputErrorNamingFileAndLine) {
  ScratchDir dir;
  const auto path = dir.file("bad.landmarks");
  writeBytes(path, GetParam().text);
  expectInputError([&] { readLandmarksFile(path); }, path, GetParam().line);
}

constexpr const char* kOk = "bioloc-landmarks 1\ncells 1\ncell 0 1 2 0.5 1\nc 1 2\n";

const BadFile kBadFiles[] = {
    {"Empty", "", 0},
    {"WrongMagic", "bioloc-landmark 1\ncells 0\n", 1},
    {"HeaderAfterComment", "# c\nbioloc-landmarks 1\ncells 0\n", 1},
    {"NoVersion", "bioloc-landmarks\ncells 0\n", 1},
    {"WrongVersion", "bioloc-landmarks 2\ncells 0\n", 1},
    {"VersionNotANumber", "bioloc-landmarks one\ncells 0\n", 1},
    {"NoCellsLine", "bioloc-landmarks 1\n# nothing\n", 2},
    {"CellBeforeCellsLine", "bioloc-landmarks 1\ncell 0 1 2 0 0\ncells 1\n", 2},
    {"SecondCellsLine", "bioloc-landmarks 1\ncells 0\ncells 0\n", 3},
    {"NegativeCount", "bioloc-landmarks 1\ncells -1\n", 2},
    {"FewerCellsThanDeclared", "bioloc-landmarks 1\ncells 2\ncell 0 1 2 0 0\n", 2},
    {"MoreCellsThanDeclared", "bioloc-landmarks 1\ncells 1\ncell 0 1 2 0 0\ncell 1 1 2 0 0\n", 4},
    {"UnknownRecord", "bioloc-landmarks 1\ncells 0\nmap maze\n", 3},
    {"CellMissingField", "bioloc-landmarks 1\ncells 1\ncell 0 1 2 0\n", 3},
    {"CellExtraField", "bioloc-landmarks 1\ncells 1\ncell 0 1 2 0 0 9\n", 3},
    {"NegativeId", "bioloc-landmarks 1\ncells 1\ncell -3 1 2 0 0\n", 3},
    {"IdNotInteger", "bioloc-landmarks 1\ncells 1\ncell 1.5 1 2 0 0\n", 3},
    {"DuplicateId", "bioloc-landmarks 1\ncells 2\ncell 4 1 2 0 0\n\ncell 4 3 4 0 0\n", 5},
    {"XNotANumber", "bioloc-landmarks 1\ncells 1\ncell 0 one 2 0 0\n", 3},
    {"YNan", "bioloc-landmarks 1\ncells 1\ncell 0 1 nan 0 0\n", 3},
    {"ThetaInfinite", "bioloc-landmarks 1\ncells 1\ncell 0 1 2 -inf 0\n", 3},
    {"TooManyCorners", "bioloc-landmarks 1\ncells 1\ncell 0 1 2 0 65537\n", 3},
    {"CornerOutsideCell", "bioloc-landmarks 1\ncells 0\nc 1 2\n", 3},
    {"CornerBeyondCount", "bioloc-landmarks 1\ncells 1\ncell 0 1 2 0 1\nc 1 2\nc 3 4\n", 5},
    {"CornerMissingField", "bioloc-landmarks 1\ncells 1\ncell 0 1 2 0 1\nc 1\n", 4},
    {"CornerNotFinite", "bioloc-landmarks 1\ncells 1\ncell 0 1 2 0 1\nc inf 2\n", 4},
    {"CornerOutOfFloatRange", "bioloc-landmarks 1\ncells 1\ncell 0 1 2 0 1\nc 1e39 2\n", 4},
    {"CellCutShortByNextCell",
     "bioloc-landmarks 1\ncells 2\ncell 0 1 2 0 2\nc 1 2\ncell 1 1 2 0 0\n", 5},
    {"TruncatedFile", "bioloc-landmarks 1\ncells 1\ncell 0 1 2 0 3\nc 1 2\n# end\n", 5},
    {"TruncatedMidLine", "bioloc-landmarks 1\ncells 1\ncell 0 1 2 0 1\nc 1", 4},
};

INSTANTIATE_TEST_SUITE_P(Classes, LandmarksFileBadInput, testing::ValuesIn(kBadFiles),
                         [](const auto& test_info) { return std::string(test_info.param.name); });

TEST(LandmarksFile, ValidFileOfTheBadInputTableReads) {
  // Guards the table above: its cases differ from this valid file only by their defect.
  ScratchDir dir;
  const auto path = dir.file("ok.landmarks");
  writeBytes(path, kOk);
  ASSERT_EQ(readLandmarksFile(path).size(), 1u);
}

TEST(LandmarksFile, MissingFileIsAnInputError) {
  ScratchDir dir;
  EXPECT_THROW(readLandmarksFile(dir.file("absent.landmarks")), InputError);
}

TEST(LandmarksFile, WriterRejectsWhatTheReaderWould) {
  ScratchDir dir;
  const auto path = dir.file("w.landmarks");
  const auto rejects = [&](const std::vector<StoredViewCell>& cells) {
    EXPECT_THROW(writeLandmarksFile(path, cells, ""), std::invalid_argument);
    EXPECT_FALSE(std::filesystem::exists(path));
  };
  rejects({{1, {0, 0, 0}, {}}, {1, {1, 1, 0}, {}}});
  rejects({{1, {NAN, 0, 0}, {}}});
  rejects({{1, {0, 0, INFINITY}, {}}});
  rejects({{1, {0, 0, 0}, {{{1.0f, NAN}}}}});
  StoredViewCell huge{1, {0, 0, 0}, {}};
  huge.landmark.corners.assign(kMaxStoredCorners + 1, Eigen::Vector2f::Zero());
  rejects({huge});
}

}  // namespace
}  // namespace bioloc
