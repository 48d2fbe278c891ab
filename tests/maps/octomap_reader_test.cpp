#include "bioloc/maps/octomap_reader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>

#include "bioloc/core/error.hpp"
#include "maps/map_test_support.hpp"
#include "maps/octomap_test_trees.hpp"

namespace bioloc {
namespace {

namespace fs = std::filesystem;

// A small tree with fine leaves of both kinds and pruned blocks of two sizes.
template <typename Tree>
Tree handBuiltTree() {
  Tree tree(0.1);
  test::setBlock(tree, 0, 0, 0, 1, true);
  test::setBlock(tree, 3, -2, 1, 1, false);
  test::setBlock(tree, 4, 2, 6, 2, true);
  test::setBlock(tree, 8, 0, 4, 4, false);
  test::setBlock(tree, -7, -5, -3, 1, true);
  return tree;
}

std::string errorOf(const std::string& bytes, const std::string& source = "tree.bt") {
  try {
    parseOctomap(bytes, source);
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), source);
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return {};
}

std::size_t errorLine(const std::string& bytes) {
  try {
    parseOctomap(bytes, "tree.bt");
  } catch (const InputError& e) {
    return e.line();
  }
  ADD_FAILURE() << "no InputError";
  return 9999;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(OctomapReader, BinaryRoundTripKeepsEveryLeafAndItsOccupancy) {
  const auto original = handBuiltTree<octomap::OcTree>();
  ASSERT_GE(test::coarseLeafCount(original), 2);
  OctomapFileHeader header;
  const OctomapTree read = parseOctomap(test::binaryBytes(original), "tree.bt", &header);
  EXPECT_TRUE(header.binary);
  EXPECT_EQ(header.tree_type, "OcTree");
  EXPECT_EQ(header.nodes, original.size());
  EXPECT_DOUBLE_EQ(header.resolution, 0.1);
  const auto* tree = dynamic_cast<const octomap::OcTree*>(read.get());
  ASSERT_NE(tree, nullptr);
  EXPECT_EQ(test::leafRecords(*tree), test::leafRecords(original));
}

TEST(OctomapReader, FullFilesOfBothTreeTypesRoundTrip) {
  const auto plain = handBuiltTree<octomap::OcTree>();
  OctomapFileHeader header;
  const OctomapTree read_plain = parseOctomap(test::fullBytes(plain), "tree.ot", &header);
  EXPECT_FALSE(header.binary);
  EXPECT_EQ(header.tree_type, "OcTree");
  const auto* p = dynamic_cast<const octomap::OcTree*>(read_plain.get());
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(test::leafRecords(*p), test::leafRecords(plain));

  auto color = handBuiltTree<octomap::ColorOcTree>();
  color.setNodeColor(0.05f, 0.05f, 0.05f, 10, 200, 30);
  const OctomapTree read_color = parseOctomap(test::fullBytes(color), "tree.ot", &header);
  EXPECT_EQ(header.tree_type, "ColorOcTree");
  const auto* c = dynamic_cast<const octomap::ColorOcTree*>(read_color.get());
  ASSERT_NE(c, nullptr);
  const auto leaves = test::leafRecords(*c);
  EXPECT_EQ(leaves, test::leafRecords(color));
  EXPECT_TRUE(std::any_of(leaves.begin(), leaves.end(),
                          [](const auto& l) { return l.r == 10 && l.g == 200 && l.b == 30; }));
}

TEST(OctomapReader, BinaryColorTreesReadAsColorTreesWithTheSameOccupancy) {
  const auto color = handBuiltTree<octomap::ColorOcTree>();
  OctomapFileHeader header;
  const OctomapTree read = parseOctomap(test::binaryBytes(color), "color.bt", &header);
  EXPECT_EQ(header.tree_type, "ColorOcTree");
  const auto* tree = dynamic_cast<const octomap::ColorOcTree*>(read.get());
  ASSERT_NE(tree, nullptr);
  // A .bt file keeps occupancy only: compare keys, depths and occupied flags.
  auto occupancy = [](std::vector<test::LeafRecord> leaves) {
    for (auto& l : leaves) l.log_odds = 0.0f, l.r = l.g = l.b = 0;
    return leaves;
  };
  EXPECT_EQ(occupancy(test::leafRecords(*tree)), occupancy(test::leafRecords(color)));
}

TEST(OctomapReader, SummaryCountsLeavesAndBounds) {
  const auto tree = handBuiltTree<octomap::OcTree>();
  const OctomapSummary s = summarizeOctomap(tree);
  EXPECT_EQ(s.tree_type, "OcTree");
  EXPECT_EQ(s.nodes, tree.size());
  EXPECT_EQ(s.occupied_leaves, 3u);  // two voxels and one 2x2x2 block
  EXPECT_EQ(s.free_leaves, 2u);      // one voxel and one 4x4x4 block
  EXPECT_EQ(s.coarse_leaves, 2u);
  const std::array<double, 3> lo{-0.7, -0.5, -0.3}, hi{1.2, 0.4, 0.8};
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(s.min[a], lo[a], 1e-6) << a;
    EXPECT_NEAR(s.max[a], hi[a], 1e-6) << a;
  }
}

TEST(OctomapReader, EmptyTreeReadsAsEmpty) {
  const octomap::OcTree empty(0.2);
  OctomapFileHeader header;
  const OctomapTree read = parseOctomap(test::binaryBytes(empty), "empty.bt", &header);
  EXPECT_EQ(header.nodes, 0u);
  EXPECT_EQ(read->size(), 0u);
}

TEST(OctomapReader, RealFilesMatchOctomapsOwnReader) {
  for (const char* name : {"fr_079.bt", "fr_078_tidyup.bt", "geb079.bt"}) {
    const fs::path path = fs::path(BIOLOC_DATA_DIR) / "octomap" / name;
    octomap::OcTree reference(0.1);
    ASSERT_TRUE(reference.readBinary(path.string())) << name;
    OctomapFileHeader header;
    const OctomapTree read = readOctomap(path, &header);
    const auto* tree = dynamic_cast<const octomap::OcTree*>(read.get());
    ASSERT_NE(tree, nullptr) << name;
    EXPECT_EQ(header.nodes, reference.size()) << name;
    EXPECT_DOUBLE_EQ(tree->getResolution(), reference.getResolution()) << name;
    EXPECT_EQ(test::leafRecords(*tree), test::leafRecords(reference)) << name;
  }
}

TEST(OctomapReader, HeaderCommentsAndBlankLinesAreSkipped) {
  std::string bytes = test::binaryBytes(handBuiltTree<octomap::OcTree>());
  const std::size_t first_newline = bytes.find('\n');
  bytes.insert(first_newline + 1, "\n# a comment\n   \n");
  EXPECT_NO_THROW(parseOctomap(bytes, "tree.bt"));
}

TEST(OctomapReader, BadHeadersNameTheLine) {
  const std::string good = test::binaryBytes(handBuiltTree<octomap::OcTree>());
  const std::size_t data_at = good.find("\ndata\n") + 1;
  const std::string payload = good.substr(data_at + 5);
  const std::string magic = "# Octomap OcTree binary file\n";
  auto withHeader = [&](const std::string& lines) { return magic + lines + "data\n" + payload; };

  EXPECT_TRUE(contains(errorOf(""), "empty file"));
  EXPECT_EQ(errorLine("# Octomap OcTree text file\nid OcTree\n"), 1u);
  EXPECT_TRUE(contains(errorOf("P5\n4 4\n255\n"), "not an OctoMap file"));
  EXPECT_TRUE(contains(errorOf(withHeader("id OcTree\nsize 5\n")), "no 'res'"));
  EXPECT_TRUE(contains(errorOf(withHeader("id OcTree\nres 0.1\n")), "no 'size'"));
  EXPECT_EQ(errorLine(withHeader("id OcTree\nsize 5\nres -0.1\n")), 4u);
  EXPECT_EQ(errorLine(withHeader("id OcTree\nsize 5\nres 0.1x\n")), 4u);
  EXPECT_EQ(errorLine(withHeader("id OcTree\nsize 5\nres nan\n")), 4u);
  EXPECT_EQ(errorLine(withHeader("id OcTree\nsize -5\nres 0.1\n")), 3u);
  EXPECT_EQ(errorLine(withHeader("id OcTree\nsize 5\nsize 5\nres 0.1\n")), 4u);
  EXPECT_EQ(errorLine(withHeader("id OcTree\nsize 5\nres 0.1\ncolour blue\n")), 5u);
  EXPECT_EQ(errorLine(withHeader("id\nsize 5\nres 0.1\n")), 2u);
  EXPECT_EQ(errorLine(magic + "id OcTree\nsize 5\nres 0.1\n"), 4u);  // no data line
  const std::string counting = errorOf(withHeader("size 5\nres 0.1\nid CountingOcTree\n"));
  EXPECT_TRUE(contains(counting, "tree.bt:4:")) << counting;
  EXPECT_TRUE(contains(counting, "unsupported tree type 'CountingOcTree'")) << counting;
  EXPECT_TRUE(
      contains(errorOf("# Octomap OcTree file\nsize 1\nres 0.1\ndata\n", "tree.ot"), "no 'id'"));
}

TEST(OctomapReader, DamagedTreeDataIsRejectedBeforeOctomapSeesIt) {
  const std::string good = test::binaryBytes(handBuiltTree<octomap::OcTree>());
  EXPECT_TRUE(contains(errorOf(good.substr(0, good.size() - 1)), "truncated"));
  EXPECT_TRUE(contains(errorOf(good + "xyz"), "3 unexpected bytes after the tree data"));

  // A wrong node count in an otherwise intact file.
  const std::size_t size_at = good.find("size ") + 5;
  const std::size_t size_end = good.find('\n', size_at);
  const std::size_t nodes = std::stoul(good.substr(size_at, size_end - size_at));
  std::string wrong_size = good;
  wrong_size.replace(size_at, size_end - size_at, std::to_string(nodes + 1));
  EXPECT_TRUE(contains(errorOf(wrong_size), "holds " + std::to_string(nodes) + " nodes"));

  // Every child "has children" at every level: deeper than OctoMap's 16 levels.
  const std::string deep = "# Octomap OcTree binary file\nid OcTree\nsize 100000\nres 0.1\ndata\n" +
                           std::string(100000, '\xff');
  EXPECT_TRUE(contains(errorOf(deep), "finest level"));

  // Data promised by the header but absent.
  EXPECT_TRUE(contains(errorOf("# Octomap OcTree binary file\nid OcTree\nsize 9\nres 0.1\ndata\n"),
                       "truncated"));
  EXPECT_TRUE(contains(errorOf("# Octomap OcTree binary file\nid OcTree\nsize 0\nres 0.1\ndata\n"
                               "\x01\x02"),
                       "size 0"));
}

TEST(OctomapReader, FullFileWithNonFiniteLogOddsIsRejected) {
  std::string bytes = test::fullBytes(handBuiltTree<octomap::OcTree>());
  const std::size_t data_at = bytes.find("\ndata\n") + 6;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(bytes.data() + data_at, &nan, sizeof(nan));  // the root's value
  EXPECT_TRUE(contains(errorOf(bytes, "tree.ot"), "not finite"));
  // A ColorOcTree's data read as an OcTree's does not decode to the promised node count.
  std::string color = test::fullBytes(handBuiltTree<octomap::ColorOcTree>());
  color.replace(color.find("ColorOcTree"), 11, "OcTree");
  errorOf(color, "tree.ot");
}

TEST(OctomapReader, FilesThatCannotBeReadNameTheFile) {
  const fs::path dir = test::freshTestDir();
  for (const fs::path& path : {dir / "absent.bt", dir}) {
    try {
      readOctomap(path);
      ADD_FAILURE() << path;
    } catch (const InputError& e) {
      EXPECT_EQ(e.source(), path.string());
    }
  }
  test::writeFile(dir / "cut.bt", "# Octomap OcTree binary file\nid OcTree\nsize 3\n");
  try {
    readOctomap(dir / "cut.bt");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), (dir / "cut.bt").string());
    EXPECT_TRUE(contains(e.what(), "data")) << e.what();
  }
}

}  // namespace
}  // namespace bioloc
