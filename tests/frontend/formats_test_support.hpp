#pragma once

// Shared by the CARMEN / TUM / case-directory tests: the scratch directory and file helpers
// (support/scratch_files.hpp), reading a whole log, and field-by-field message comparison.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/carmen_messages.hpp"
#include "bioloc/frontend/carmen_reader.hpp"
#include "support/scratch_files.hpp"

namespace bioloc::test {

/// @brief Every message of a log.
inline std::vector<carmen::Message> readAll(const std::filesystem::path& path) {
  carmen::LogReader reader(path);
  std::vector<carmen::Message> messages;
  while (auto m = reader.next()) messages.push_back(std::move(*m));
  return messages;
}

/// @brief Checks that f() throws an InputError about file `source` at `line`.
template <typename F>
void expectInputError(F&& f, const std::filesystem::path& source, std::size_t line) {
  try {
    f();
    ADD_FAILURE() << "no InputError for " << source << ":" << line;
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), source.string()) << e.what();
    EXPECT_EQ(e.line(), line) << e.what();
    const std::string prefix =
        line == 0 ? source.string() + ": " : source.string() + ":" + std::to_string(line) + ": ";
    EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
    EXPECT_GT(std::strlen(e.what()), prefix.size()) << "the message must say what is wrong";
  }
}

inline void expectSamePose(const Pose2D& a, const Pose2D& b) {
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.theta, b.theta);
}

inline void expectSameStamps(const carmen::MessageStamps& a, const carmen::MessageStamps& b) {
  EXPECT_EQ(a.ipc, b.ipc);
  EXPECT_EQ(a.host, b.host);
  EXPECT_EQ(a.logger, b.logger);
}

/// @brief Bitwise-equal floats, or both NaN.
inline bool sameFloat(float a, float b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

/// @brief Every field of two messages equal (ranges: equal or both NaN).
inline void expectSameMessage(const carmen::Message& a, const carmen::Message& b) {
  ASSERT_EQ(a.index(), b.index());
  if (const auto* x = std::get_if<carmen::OdomMessage>(&a)) {
    const auto& y = std::get<carmen::OdomMessage>(b);
    expectSamePose(x->pose, y.pose);
    EXPECT_EQ(x->tv, y.tv);
    EXPECT_EQ(x->rv, y.rv);
    EXPECT_EQ(x->accel, y.accel);
    expectSameStamps(x->stamps, y.stamps);
  } else if (const auto* l = std::get_if<carmen::LaserMessage>(&a)) {
    const auto& m = std::get<carmen::LaserMessage>(b);
    EXPECT_EQ(l->type, m.type);
    EXPECT_EQ(l->scan.stamp, m.scan.stamp);
    EXPECT_EQ(l->scan.angle_min, m.scan.angle_min);
    EXPECT_EQ(l->scan.angle_increment, m.scan.angle_increment);
    EXPECT_EQ(l->scan.range_min, m.scan.range_min);
    EXPECT_EQ(l->scan.range_max, m.scan.range_max);
    ASSERT_EQ(l->scan.ranges.size(), m.scan.ranges.size());
    for (std::size_t i = 0; i < l->scan.ranges.size(); ++i) {
      EXPECT_TRUE(sameFloat(l->scan.ranges[i], m.scan.ranges[i]))
          << "beam " << i << ": " << l->scan.ranges[i] << " vs " << m.scan.ranges[i];
    }
    expectSamePose(l->scan.sensor_offset, m.scan.sensor_offset);
    expectSamePose(l->laser_pose, m.laser_pose);
    expectSamePose(l->robot_pose, m.robot_pose);
    EXPECT_EQ(l->laser_kind, m.laser_kind);
    EXPECT_EQ(l->accuracy, m.accuracy);
    EXPECT_EQ(l->remission_mode, m.remission_mode);
    EXPECT_EQ(l->remissions, m.remissions);
    EXPECT_EQ(l->tv, m.tv);
    EXPECT_EQ(l->rv, m.rv);
    EXPECT_EQ(l->forward_safety_dist, m.forward_safety_dist);
    EXPECT_EQ(l->side_safety_dist, m.side_safety_dist);
    EXPECT_EQ(l->turn_axis, m.turn_axis);
    expectSameStamps(l->stamps, m.stamps);
  } else if (const auto* t = std::get_if<carmen::TruePosMessage>(&a)) {
    const auto& u = std::get<carmen::TruePosMessage>(b);
    expectSamePose(t->true_pose, u.true_pose);
    expectSamePose(t->odom_pose, u.odom_pose);
    expectSameStamps(t->stamps, u.stamps);
  } else {
    const auto& p = std::get<carmen::ParamMessage>(a);
    const auto& q = std::get<carmen::ParamMessage>(b);
    EXPECT_EQ(p.name, q.name);
    EXPECT_EQ(p.value, q.value);
    expectSameStamps(p.stamps, q.stamps);
  }
}

}  // namespace bioloc::test
