#include "bioloc/frontend/cloud_scan_log.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "bioloc/core/error.hpp"
#include "frontend/formats_test_support.hpp"

namespace bioloc {
namespace {

TEST(CloudScanLog, NodesStartScansWithTheirPoses) {
  test::ScratchDir dir;
  test::writeBytes(dir.file("log.txt"),
                   "# two scans\n"
                   "NODE 1 2 0.5 0 0.1 1.57\n"
                   "0.5 -1 2\n"
                   "\n"
                   "3 4 5\n"
                   "NODE -1 -2 0 0.01 0 0\n"
                   "7\t8  9\r\n");
  const std::vector<ScanLogEntry> scans = readScanLog(dir.file("log.txt"));
  ASSERT_EQ(scans.size(), 2u);
  EXPECT_EQ(scans[0].pose.x, 1.0);
  EXPECT_EQ(scans[0].pose.y, 2.0);
  EXPECT_EQ(scans[0].pose.z, 0.5);
  EXPECT_EQ(scans[0].pose.pitch, 0.1);
  EXPECT_EQ(scans[0].pose.yaw, 1.57);
  ASSERT_EQ(scans[0].points.size(), 2u);
  EXPECT_EQ(scans[0].points[0], Eigen::Vector3f(0.5f, -1.0f, 2.0f));
  EXPECT_EQ(scans[0].points[1], Eigen::Vector3f(3.0f, 4.0f, 5.0f));
  EXPECT_EQ(scans[1].pose.roll, 0.01);
  ASSERT_EQ(scans[1].points.size(), 1u);
  EXPECT_EQ(scans[1].points[0], Eigen::Vector3f(7.0f, 8.0f, 9.0f));
}

TEST(CloudScanLog, APlainPointFileIsOneScanAtTheOrigin) {
  test::ScratchDir dir;
  test::writeBytes(dir.file("p.dat"), "1 2 3\n4 5 6\n");
  const auto scans = readScanLog(dir.file("p.dat"));
  ASSERT_EQ(scans.size(), 1u);
  EXPECT_EQ(scans[0].pose.x, 0.0);
  EXPECT_EQ(scans[0].pose.yaw, 0.0);
  EXPECT_EQ(scans[0].points.size(), 2u);
}

TEST(CloudScanLog, BadLinesNameFileAndLine) {
  test::ScratchDir dir;
  const std::pair<std::string, std::size_t> bad[] = {
      {"1 2 3\n1 2\n", 2},
      {"1 2 3\n1 2 3 4\n", 2},
      {"NODE 0 0 0 0 0\n", 1},
      {"# c\nNODE 0 0 0 0 0 zero\n", 2},
      {"1 2 x\n", 1},
      {"1 2 3\n\n1 inf 3\n", 3},
      {"1 2 nan\n", 1},
      {"POINT 1 2\n", 1},
      // finite as a double, infinite as the float a point is stored in (found by fuzz_scan_log)
      {"1 2 3\n0.5 -4.4e60 0.5\n", 2},
      {"1e39 0 0\n", 1},
  };
  int n = 0;
  for (const auto& [text, line] : bad) {
    const auto path = dir.file("bad" + std::to_string(n++) + ".dat");
    test::writeBytes(path, text);
    test::expectInputError([&] { readScanLog(path); }, path, line);
  }
  test::writeBytes(dir.file("empty.dat"), "# nothing\nNODE 0 0 0 0 0 0\n");
  test::expectInputError([&] { readScanLog(dir.file("empty.dat")); }, dir.file("empty.dat"), 0);
  test::expectInputError([&] { readScanLog(dir.file("absent.dat")); }, dir.file("absent.dat"), 0);
}

// OctoMap's sample scan (octomap/share/data/scan.dat), bundled gzip-compressed.
TEST(CloudScanLog, OctomapSampleScanReads) {
  const auto path = std::filesystem::path(BIOLOC_DATA_DIR) / "octomap" / "scan.dat.gz";
  const auto scans = readScanLog(path);
  ASSERT_EQ(scans.size(), 1u);
  EXPECT_EQ(scans[0].points.size(), 88206u);  // one point per line of the file
  EXPECT_EQ(scans[0].points.front(), Eigen::Vector3f(-0.0434742f, -4.82982f, 0.499645f));
}

}  // namespace
}  // namespace bioloc
