// Embeds bioloc in another program: load a map, stream a log's scans into the pose-cell
// localizer one by one, as a robot's own loop would, and print where it ends up.
#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <optional>
#include <variant>

#include "bioloc/bioloc.hpp"
#include "bioloc/frontend/carmen_reader.hpp"
#include "bioloc/frontend/tum_io.hpp"
#include "bioloc/maps/map_loader.hpp"

namespace {

// The ground-truth pose nearest in time, for the error printed at the end.
std::optional<bioloc::Pose2D> truthAt(const bioloc::Trajectory& truth, double stamp) {
  const bioloc::StampedPose* best = nullptr;
  for (const bioloc::StampedPose& p : truth) {
    if (best == nullptr || std::abs(p.stamp - stamp) < std::abs(best->stamp - stamp)) best = &p;
  }
  if (best == nullptr || std::abs(best->stamp - stamp) > 0.05) return std::nullopt;
  return best->pose;
}

int run(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: bioloc_embed MAP.yaml RUN.log [GROUNDTRUTH.tum]\n");
    return 2;
  }
  const bioloc::OccupancyGrid map = bioloc::loadMap(argv[1]);
  const std::unique_ptr<bioloc::MapLocalizer> localizer = bioloc::makeLocalizer(
      bioloc::LocalizationMethod::PoseCell, bioloc::localizationPreset("default"), map);
  localizer->initializeGlobal();  // no prior: the robot could be anywhere
  // The driver turns odometry poses into motions and skips scans inside the method's gate.
  bioloc::LocalizationDriver driver(*localizer, localizer->gate(), localizer->odometryNoise());
  const bioloc::Trajectory truth = argc > 3 ? bioloc::readTum(argv[3]) : bioloc::Trajectory{};

  bioloc::carmen::LogReader log(argv[2]);
  double error_sum = 0.0;
  std::size_t scored = 0;
  bioloc::StampedPose last{};
  while (const std::optional<bioloc::carmen::Message> message = log.next()) {
    const auto* laser = std::get_if<bioloc::carmen::LaserMessage>(&*message);
    if (laser == nullptr) continue;  // ODOM lines: each scan carries its odometry pose
    last = driver.processScan(laser->robot_pose, laser->scan);
    if (const auto true_pose = truthAt(truth, last.stamp)) {
      error_sum += std::hypot(last.pose.x - true_pose->x, last.pose.y - true_pose->y);
      ++scored;
    }
  }
  std::printf("%zu scans, %zu updates; last pose %.3f %.3f %.3f\n", driver.scans(),
              driver.updates(), last.pose.x, last.pose.y, last.pose.theta);
  if (scored > 0) {
    std::printf("mean error %.4f m over %zu scans\n", error_sum / static_cast<double>(scored),
                scored);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bioloc_embed: %s\n", e.what());
    return 1;
  }
}
