// readTum / writeTum: round trips, quaternions written by other tools, and bad input.

#include "bioloc/frontend/tum_io.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <ostream>
#include <random>
#include <stdexcept>

#include "formats_test_support.hpp"

namespace bioloc {
namespace {

using test::expectInputError;
using test::ScratchDir;
using test::writeBytes;

constexpr double kPi = std::numbers::pi;

double angleDifference(double a, double b) { return std::abs(normalizeAngle(a - b)); }

TEST(TumIo, RoundTripKeepsStampsPositionsAndYaw) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> xy(-500.0, 500.0);
  std::uniform_real_distribution<double> yaw(-kPi, kPi);
  Trajectory trajectory;
  double stamp = 1305031102.175304;
  for (int i = 0; i < 500; ++i) {
    stamp += i % 7 == 0 ? 0.0 : 0.0333;  // repeated stamps are allowed
    trajectory.push_back({stamp, {xy(rng), xy(rng), yaw(rng)}});
  }
  trajectory.push_back({stamp + 1, {0, 0, kPi}});  // yaw at the wrap-around
  trajectory.push_back({stamp + 2, {0, 0, -kPi + 1e-12}});
  ScratchDir dir;
  for (const char* name : {"t.tum", "t.tum.gz"}) {
    const auto path = dir.file(name);
    writeTum(path, trajectory);
    EXPECT_FALSE(std::filesystem::exists(dir.file(std::string(name) + ".tmp")));
    const Trajectory back = readTum(path);
    ASSERT_EQ(back.size(), trajectory.size());
    for (std::size_t i = 0; i < back.size(); ++i) {
      // Stamps and positions are written with 6 decimals, the quaternion with 9.
      EXPECT_NEAR(back[i].stamp, trajectory[i].stamp, 5e-7) << i;
      EXPECT_NEAR(back[i].pose.x, trajectory[i].pose.x, 5e-7) << i;
      EXPECT_NEAR(back[i].pose.y, trajectory[i].pose.y, 5e-7) << i;
      EXPECT_LT(angleDifference(back[i].pose.theta, trajectory[i].pose.theta), 5e-9) << i;
      EXPECT_GT(back[i].pose.theta, -kPi - 1e-15);
      EXPECT_LE(back[i].pose.theta, kPi);
    }
  }
}

TEST(TumIo, WritesTheDocumentedLineFormat) {
  ScratchDir dir;
  const auto path = dir.file("format.tum");
  writeTum(path, {{12.5, {1.25, -2.5, kPi / 2}}});
  const std::string text = test::readBytes(path);
  // yaw = pi/2: q = (0, 0, sin(pi/4), cos(pi/4)).
  EXPECT_NE(text.find("12.500000 1.250000 -2.500000 0 0 0 0.707106781 0.707106781\n"),
            std::string::npos)
      << text;
}

// The writer formats with std::to_chars; printf's "%.6f"/"%.9f" is the documented format
// (and what earlier files hold), so both must give the same text for any pose.
TEST(TumIo, LinesMatchPrintfFixedFormatting) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> wide(-1e6, 1e6);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> yaw(-kPi, kPi);
  Trajectory trajectory;
  double stamp = 0.0;
  for (int i = 0; i < 3000; ++i) {
    stamp += std::abs(unit(rng)) * 1e3;
    // Halfway cases, tiny values (that print as -0.000000) and large ones.
    const double x = i % 3 == 0 ? wide(rng) : (i % 3 == 1 ? unit(rng) * 1e-7 : 0.0000005 * i);
    trajectory.push_back({stamp, {x, -x * 0.5 - 1e-9, yaw(rng)}});
  }
  trajectory.push_back({stamp + 1, {-0.0, 0.0, -0.0}});
  ScratchDir dir;
  const auto path = dir.file("printf.tum");
  writeTum(path, trajectory);
  std::string expected = "# timestamp x y z qx qy qz qw\n";
  char line[256];
  for (const StampedPose& p : trajectory) {
    std::snprintf(line, sizeof line, "%.6f %.6f %.6f 0 0 0 %.9f %.9f\n", p.stamp, p.pose.x,
                  p.pose.y, std::sin(p.pose.theta / 2.0), std::cos(p.pose.theta / 2.0));
    expected += line;
  }
  EXPECT_EQ(test::readBytes(path), expected);
}

TEST(TumIo, ReadsAnyUnitQuaternionWithCommentsAndCrLf) {
  // Quaternions as another tool may write them: -q (the same rotation), not exactly
  // normalized, and with a z value that must be ignored.
  const double yaw = 2.5;
  const double s = std::sin(yaw / 2);
  const double c = std::cos(yaw / 2);
  ScratchDir dir;
  const auto path = dir.file("other.tum");
  std::string text = "# timestamp tx ty tz qx qy qz qw\r\n\r\n";
  text += "1.0 3 4 0.7 0 0 " + std::to_string(s) + " " + std::to_string(c) + "\r\n";
  text += "2.0 3 4 0 -0 -0 " + std::to_string(-s) + " " + std::to_string(-c) + "\r\n";
  text +=
      "  3.0\t3 4 0 0 0 " + std::to_string(s * 1.0005) + " " + std::to_string(c * 1.0005) + "  \n";
  text += "4.0 0 0 0 0 0 0 1";  // no final newline
  writeBytes(path, text);
  const Trajectory t = readTum(path);
  ASSERT_EQ(t.size(), 4u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(t[i].stamp, static_cast<double>(i + 1));
    EXPECT_EQ(t[i].pose.x, 3.0);
    EXPECT_EQ(t[i].pose.y, 4.0);
    EXPECT_LT(angleDifference(t[i].pose.theta, yaw), 1e-5) << i;
  }
  EXPECT_EQ(t[3].pose.theta, 0.0);
}

TEST(TumIo, SmallTiltIsAcceptedLargeTiltIsNot) {
  // Roll of 0.5 degrees about x, then yaw: still planar enough.
  const auto line = [](double roll) {
    const double h = roll / 2;
    // q = q_yaw(0.3) * q_roll(roll)
    const double cy = std::cos(0.15);
    const double sy = std::sin(0.15);
    const double qw = cy * std::cos(h);
    const double qx = cy * std::sin(h);
    const double qy = sy * std::sin(h);
    const double qz = sy * std::cos(h);
    return "1 0 0 0 " + std::to_string(qx) + " " + std::to_string(qy) + " " + std::to_string(qz) +
           " " + std::to_string(qw) + "\n";
  };
  ScratchDir dir;
  const auto ok = dir.file("ok.tum");
  writeBytes(ok, line(0.5 * kPi / 180));
  const Trajectory t = readTum(ok);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_NEAR(t[0].pose.theta, 0.3, 1e-5);
  const auto tilted = dir.file("tilted.tum");
  writeBytes(tilted, line(5.0 * kPi / 180));
  expectInputError([&] { readTum(tilted); }, tilted, 1);
}

struct BadTum {
  const char* name;
  std::string line;
};

void PrintTo(const BadTum& value, std::ostream* os) { *os << value.name; }

class TumBadInput : public testing::TestWithParam<BadTum> {};

TEST_P(TumBadInput, ThrowsInputErrorNamingFileAndLine) {
  ScratchDir dir;
  const auto path = dir.file(std::string(GetParam().name) + ".tum");
  writeBytes(path, "# header\n5 0 0 0 0 0 0 1\n" + GetParam().line + "9 0 0 0 0 0 0 1\n");
  expectInputError([&] { readTum(path); }, path, 3);
}

INSTANTIATE_TEST_SUITE_P(EachClass, TumBadInput,
                         testing::Values(BadTum{"too_few_fields", "6 0 0 0 0 0 1\n"},
                                         BadTum{"too_many_fields", "6 0 0 0 0 0 0 1 7\n"},
                                         BadTum{"not_a_number", "6 0 zero 0 0 0 0 1\n"},
                                         BadTum{"trailing_garbage", "6 0 0 0 0 0 0 1x\n"},
                                         BadTum{"nan_position", "6 nan 0 0 0 0 0 1\n"},
                                         BadTum{"inf_stamp", "inf 0 0 0 0 0 0 1\n"},
                                         BadTum{"not_unit", "6 0 0 0 0 0 0 1.01\n"},
                                         BadTum{"zero_quaternion", "6 0 0 0 0 0 0 0\n"},
                                         BadTum{"upside_down", "6 0 0 0 1 0 0 0\n"},
                                         BadTum{"backwards_stamp", "4.999 0 0 0 0 0 0 1\n"}),
                         [](const testing::TestParamInfo<BadTum>& param_info) {
                           return std::string(param_info.param.name);
                         });

TEST(TumIo, MissingFileIsAnInputError) {
  ScratchDir dir;
  expectInputError([&] { readTum(dir.file("none.tum")); }, dir.file("none.tum"), 0);
}

TEST(TumIo, EmptyFileIsAnEmptyTrajectory) {
  ScratchDir dir;
  const auto path = dir.file("empty.tum");
  writeTum(path, {});
  EXPECT_TRUE(readTum(path).empty());
}

TEST(TumIo, WriteRejectsWhatReadWouldReject) {
  ScratchDir dir;
  const auto path = dir.file("bad.tum");
  EXPECT_THROW(writeTum(path, {{0, {NAN, 0, 0}}}), std::invalid_argument);
  EXPECT_THROW(writeTum(path, {{0, {0, 0, INFINITY}}}), std::invalid_argument);
  EXPECT_THROW(writeTum(path, {{2, {0, 0, 0}}, {1, {0, 0, 0}}}), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_THROW(writeTum(dir.file("no_dir") / "x.tum", {}), std::runtime_error);
}

TEST(TumIo, SortByStampWarningNamesTheRunAndCountsTheMovedPoses) {
  // Stamps 0, 1, 2, then the clock jumps back to 0.5: 2 poses are out of order.
  Trajectory backwards{
      {0, {0, 0, 0}}, {1, {1, 0, 0}}, {2, {2, 0, 0}}, {0.5, {3, 0, 0}}, {1.5, {4, 0, 0}}};
  Trajectory in_study = backwards;
  testing::internal::CaptureStderr();
  EXPECT_EQ(sortByStampWarning(backwards), 2u);
  EXPECT_EQ(testing::internal::GetCapturedStderr(),
            "bioloc: warning: the log's clock goes backwards; 2 poses written in stamp order "
            "instead of log order\n");
  for (std::size_t k = 1; k < backwards.size(); ++k) {
    EXPECT_LE(backwards[k - 1].stamp, backwards[k].stamp) << k;
  }
  testing::internal::CaptureStderr();
  EXPECT_EQ(sortByStampWarning(in_study, "mcl run 2"), 2u);
  EXPECT_EQ(testing::internal::GetCapturedStderr(),
            "bioloc: warning: mcl run 2: the log's clock goes backwards; 2 poses written in "
            "stamp order instead of log order\n");
  testing::internal::CaptureStderr();
  EXPECT_EQ(sortByStampWarning(in_study, "mcl run 2"), 0u);  // sorted now: no warning
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

}  // namespace
}  // namespace bioloc
