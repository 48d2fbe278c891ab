// Competing packets: places the scans support equally must keep their activity (neither
// merged nor dropped) until the evidence separates them. The relative global inhibition
// compares a cell with the activity near it (posecell.global_inhibition_reach), so a weaker
// packet far from the strongest is trimmed in proportion to its own peak, not starved,
// as long as it holds posecell.global_inhibition_floor of the strongest's peak.

#include <cmath>
#include <optional>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "bioloc/core/posecell/activity_init.hpp"
#include "bioloc/core/posecell/detail/activity_ops.hpp"
#include "bioloc/core/posecell/pose_cell_localizer.hpp"
#include "bioloc/core/posecell/pose_cell_network.hpp"
#include "core/posecell/dense_reference.hpp"
#include "core/posecell/synthetic_world.hpp"

namespace bioloc {
namespace {

namespace ref = posecell::reference;
using posecell::synthetic::flatGrid;

TEST(RegionalInhibition, MatchesDenseReference) {
  const posecell::PoseCellGeometry g = ref::smallGeometry();  // 3 x 3 x 3 bricks
  std::mt19937 rng(53);
  for (const int reach : {1, 2}) {
    for (const double fraction : {0.05, 0.4}) {
      for (const double floor : {0.0, 0.3}) {
        ref::DenseVolume dense = ref::randomActivity(g, rng);
        posecell::BrickField field;
        ref::toField(dense, field);
        posecell::PassWorkspace ws;
        posecell::inhibitRegionally(field, static_cast<float>(fraction), reach,
                                    static_cast<float>(floor), ws);
        ref::inhibitRegionally(dense, fraction, reach, floor);
        ref::expectMatches(field, dense, 1e-6);
      }
    }
  }
}

posecell::PoseCellGeometry roomGeometry(double size_m) {
  GridGeometry map;
  map.resolution = 0.05;
  map.width = static_cast<int>(size_m / map.resolution);
  map.height = map.width;
  return posecell::PoseCellGeometry::covering(map, 0.1, 5.0 * 3.14159265358979323846 / 180.0);
}

// A field of few bricks tests each held brick for its region, a field of many looks the
// region up in the brick directory; both must find the reference's maxima, across the
// theta wrap too (72 bins: 9 theta bricks, more than a region spans).
TEST(RegionalInhibition, BothWaysOfFindingTheNearbyMaximumMatchTheReference) {
  EXPECT_TRUE(posecell::regionalMaximaByScan(27, 1));
  EXPECT_FALSE(posecell::regionalMaximaByScan(28, 1));
  EXPECT_TRUE(posecell::regionalMaximaByScan(125, 2));
  EXPECT_FALSE(posecell::regionalMaximaByScan(126, 2));
  struct Case {
    double room_m;  // 0: the small network (3 x 3 x 3 bricks)
    int reach;
    bool by_scan;
  };
  // Every brick holds activity: 27, 2 x 2 x 9 = 36 and 4 x 4 x 9 = 144 bricks.
  const Case cases[] = {{0.0, 1, true}, {0.0, 2, true},  {1.6, 1, false},
                        {1.6, 2, true}, {3.0, 1, false}, {3.0, 2, false}};
  std::mt19937 rng(59);
  for (const Case& c : cases) {
    const posecell::PoseCellGeometry g =
        c.room_m > 0.0 ? roomGeometry(c.room_m) : ref::smallGeometry();
    ref::DenseVolume dense = ref::randomActivity(g, rng);
    posecell::BrickField field;
    ref::toField(dense, field);
    EXPECT_EQ(posecell::regionalMaximaByScan(field.size(), c.reach), c.by_scan)
        << field.size() << " bricks";
    posecell::PassWorkspace ws;
    posecell::inhibitRegionally(field, 0.3f, c.reach, 0.1f, ws);
    ref::inhibitRegionally(dense, 0.3, c.reach, 0.1);
    ref::expectMatches(field, dense, 1e-6);
  }
}

TEST(RegionalInhibition, TrimsADistantWeakPacketByItsOwnPeak) {
  const posecell::PoseCellGeometry g = roomGeometry(12.0);
  posecell::BrickField field(g);
  field.addValue(10, 10, 5, 1.0f);
  field.addValue(11, 10, 5, 0.5f);
  field.addValue(90, 80, 40, 0.1f);  // 10 bricks away in x and y, 4 in theta
  field.addValue(91, 80, 40, 0.05f);
  posecell::BrickField global = field;
  posecell::PassWorkspace ws;
  posecell::inhibitRegionally(field, 0.2f, 2, 0.0f, ws);
  EXPECT_FLOAT_EQ(field.value(10, 10, 5), 0.8f);
  EXPECT_FLOAT_EQ(field.value(11, 10, 5), 0.3f);
  EXPECT_FLOAT_EQ(field.value(90, 80, 40), 0.08f);
  EXPECT_FLOAT_EQ(field.value(91, 80, 40), 0.03f);
  // Against the whole network's maximum the weak packet dies at once.
  posecell::inhibitGlobally(global, 0.2f, ws);
  EXPECT_FLOAT_EQ(global.value(10, 10, 5), 0.8f);
  EXPECT_EQ(global.value(90, 80, 40), 0.0f);
}

TEST(RegionalInhibition, ADistantPacketBelowTheFloorIsInhibitedAgainstTheStrongest) {
  const posecell::PoseCellGeometry g = roomGeometry(12.0);
  posecell::BrickField field(g);
  field.addValue(10, 10, 5, 1.0f);
  field.addValue(90, 80, 40, 0.1f);  // far away, below 0.25 of the peak
  field.addValue(50, 20, 60, 0.4f);  // far away, above it
  posecell::PassWorkspace ws;
  posecell::inhibitRegionally(field, 0.2f, 2, 0.25f, ws);
  EXPECT_FLOAT_EQ(field.value(10, 10, 5), 0.8f);
  EXPECT_FLOAT_EQ(field.value(90, 80, 40), 0.05f);  // 0.1 - 0.2 * 0.25 * 1.0
  EXPECT_FLOAT_EQ(field.value(50, 20, 60), 0.32f);  // 0.4 - 0.2 * 0.4: its own scale
}

TEST(RegionalInhibition, ReachWrapsAroundTheHeading) {
  const posecell::PoseCellGeometry g = roomGeometry(12.0);  // 72 bins: 9 theta bricks
  ASSERT_EQ(g.ntheta, 72);
  posecell::BrickField field(g);
  field.addValue(40, 40, 1, 1.0f);   // theta brick 0
  field.addValue(40, 40, 70, 0.1f);  // theta brick 8: next to brick 0 across the wrap
  field.addValue(40, 40, 36, 0.1f);  // theta brick 4: out of reach
  posecell::PassWorkspace ws;
  posecell::inhibitRegionally(field, 0.2f, 1, 0.0f, ws);
  EXPECT_EQ(field.value(40, 40, 70), 0.0f);
  EXPECT_FLOAT_EQ(field.value(40, 40, 36), 0.08f);
}

TEST(RegionalInhibition, OnePacketAloneIsTrimmedExactlyAsByTheWholeNetwork) {
  const posecell::PoseCellGeometry g = roomGeometry(12.0);
  posecell::BrickField regional(g);
  std::mt19937 rng(59);
  std::uniform_real_distribution<float> value(0.01f, 1.0f);
  for (int t = 30; t < 45; ++t) {  // a packet over 2 x 2 x 2 bricks
    for (int y = 50; y < 62; ++y) {
      for (int x = 20; x < 34; ++x) regional.addValue(x, y, t, value(rng));
    }
  }
  posecell::BrickField global = regional;
  posecell::PassWorkspace ws;
  posecell::inhibitRegionally(regional, 0.3f, 2, 0.25f, ws);
  posecell::inhibitGlobally(global, 0.3f * global.maxValue(), ws);
  ASSERT_EQ(regional.activeCellCount(), global.activeCellCount());
  global.forEachActive([&](int x, int y, int t, float v) {
    EXPECT_EQ(regional.value(x, y, t), v) << x << " " << y << " " << t;
  });
}

// The weight of the packet within 0.3 m and 0.3 rad of `pose`, if there is one.
std::optional<double> weightNear(const HypothesisList& hypotheses, const Pose2D& pose) {
  for (const Hypothesis& h : hypotheses) {
    if (std::hypot(h.pose.x - pose.x, h.pose.y - pose.y) < 0.3 &&
        std::abs(normalizeAngle(h.pose.theta - pose.theta)) < 0.3) {
      return h.weight;
    }
  }
  return std::nullopt;
}

const Pose2D kStrongPacket{3.0, 3.0, 0.5};
const Pose2D kWeakPacket{11.0, 11.0, -2.0};  // 8 m and 2.5 rad from the strong one

// The hypotheses after 300 steps without motion or scans from a packet of activity 1 at
// kStrongPacket and one of `weak` at kWeakPacket.
HypothesisList twoPacketsLeftAlone(const PoseCellParams& params, double weak) {
  PoseCellNetwork net(flatGrid(14.0), params);
  net.inject(kStrongPacket, 1.0);
  net.inject(kWeakPacket, weak);
  for (int i = 0; i < 300; ++i) net.step({0.0, 0.0, 0.0}, nullptr);
  return net.lastPacket().heaviest;
}

// Two packets, one with twice the other's activity, 8 m apart; no scan favours either.
// Both must live as long as nothing tells them apart. Not quite in the same proportion:
// pruning stays relative to the whole network's maximum, so it cuts a little more of the
// weaker one's tail each step (measured: 0.49 to 0.32 over these 300 steps).
TEST(CompetingPackets, TwoUnequalPacketsFarApartBothLiveWithoutEvidence) {
  PoseCellParams params;
  params.global_inhibition_floor = 0.25;
  const HypothesisList kept = twoPacketsLeftAlone(params, 0.5);
  const std::optional<double> wa = weightNear(kept, kStrongPacket);
  const std::optional<double> wb = weightNear(kept, kWeakPacket);
  ASSERT_TRUE(wa.has_value());
  ASSERT_TRUE(wb.has_value());
  EXPECT_GT(*wb / *wa, 0.25);
  EXPECT_LT(*wb / *wa, 0.5);
  EXPECT_GT(*wa + *wb, 0.95);
  // Compared with the whole network's maximum (eq. 7 as printed), the weaker one starves.
  params.global_inhibition_reach = 0;
  EXPECT_FALSE(weightNear(twoPacketsLeftAlone(params, 0.5), kWeakPacket).has_value());
}

// A place far weaker than the tracked packet is a leftover, not a rival: it must fade, or
// on a large map one that later fits a few scans better takes the belief over (a 10^4 m2
// campus lost a converged pose that way with a purely regional inhibition).
TEST(CompetingPackets, AFarWeakerDistantPacketFades) {
  PoseCellParams params;
  ASSERT_EQ(params.global_inhibition_floor, 0.25);
  const HypothesisList kept = twoPacketsLeftAlone(params, 0.2);
  ASSERT_TRUE(weightNear(kept, kStrongPacket).has_value());
  EXPECT_FALSE(weightNear(kept, kWeakPacket).has_value());
  // Purely regional, it would live on.
  params.global_inhibition_floor = 0.0;
  EXPECT_TRUE(weightNear(twoPacketsLeftAlone(params, 0.2), kWeakPacket).has_value());
}

// Twin rooms: every scan fits both alike. A view-cell-like injection on one copy must not
// make the network drop the other: both stay hypotheses with a real share.
TEST(CompetingPackets, TwinRoomsKeepBothPlacesAfterAnInjectionOnOne) {
  static const posecell::synthetic::SyntheticWorld world = posecell::synthetic::makeTwinLRooms(0.1);
  const auto run = [&](int reach) {
    PoseCellParams params;
    params.global_inhibition_reach = reach;
    PoseCellLocalizer loc(world.field, world.field, world.free, params);
    loc.initializeGlobal();
    std::mt19937 rng(61);
    Pose2D robot{posecell::synthetic::kTwinOffset + 0.8, 0.8, 0.0};
    PoseEstimate estimate;
    for (int i = 0; i < 30; ++i) {
      const Pose2D motion{0.1, 0.0, 0.02};
      robot = compose(robot, motion);
      estimate =
          loc.update(motion, posecell::synthetic::simulateScan(world, robot, 180, 0.01, rng));
      if (i == 1) loc.inject(robot, 0.3);
    }
    return std::pair{estimate, robot};
  };
  const auto [estimate, robot] = run(2);
  const Pose2D twin{robot.x + posecell::synthetic::kTwinShift, robot.y, robot.theta};
  const std::optional<double> here = weightNear(estimate.hypotheses, robot);
  const std::optional<double> there = weightNear(estimate.hypotheses, twin);
  ASSERT_TRUE(here.has_value());
  ASSERT_TRUE(there.has_value());
  EXPECT_GT(*there, 0.2) << "here " << *here;
  EXPECT_GT(*here, 0.2);
  EXPECT_GT(*here + *there, 0.9);  // the rest lies below the packet threshold
  // With inhibition against the whole network's maximum, the injection decides.
  const auto [old_estimate, old_robot] = run(0);
  ASSERT_TRUE(weightNear(old_estimate.hypotheses, old_robot).has_value());
  const Pose2D old_twin{old_robot.x + posecell::synthetic::kTwinShift, old_robot.y,
                        old_robot.theta};
  EXPECT_FALSE(weightNear(old_estimate.hypotheses, old_twin).has_value());
}

}  // namespace
}  // namespace bioloc
