#pragma once

#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "bench_data.hpp"
#include "bioloc/core/likelihood_grid_builder.hpp"
#include "bioloc/core/pose2d.hpp"
#include "bioloc/core/posecell/pose_cell_network.hpp"
#include "bioloc/frontend/carmen_reader.hpp"
#include "bioloc/frontend/case_directory.hpp"
#include "bioloc/frontend/localization_config.hpp"
#include "bioloc/maps/map_loader.hpp"

namespace bench {

/// @brief A stretch of real tracking: the pose-cell network of the default preset as
/// `bioloc localize` runs it on a bundled case, stopped after `warmup` scans, and the
/// motions and scans of the `window` updates that follow. Replaying the window from the
/// stored activity times the steps on the packets tracking really holds (their size is
/// the run's, not a hand-made one).
struct TrackingReplay {
  bioloc::LikelihoodGrid field;
  std::unique_ptr<bioloc::PoseCellNetwork> network;
  bioloc::posecell::BrickField start;
  std::vector<bioloc::Pose2D> motions;
  std::vector<bioloc::LaserScan> scans;
  double mean_cells = 0.0;  ///< active cells after each step of the window, averaged
};

/// @brief Builds the replay of a bundled case (every scan is an update in the default
/// preset, whose gate is zero). Throws std::runtime_error when the case is missing or
/// shorter than warmup + window scans.
inline std::unique_ptr<TrackingReplay> makeTrackingReplay(const std::string& case_name,
                                                          std::size_t warmup, std::size_t window) {
  const bioloc::CaseDirectory dir{dataDirectory() / case_name};
  const bioloc::CaseMeta meta = bioloc::readCaseMeta(dir.meta());
  if (!meta.initial_pose) throw std::runtime_error(case_name + ": not a tracking case");
  const bioloc::OccupancyGrid map = bioloc::loadMap(dir.mapYaml());
  const bioloc::PoseCellSetup setup = bioloc::localizationPreset("default").posecell;
  auto r = std::make_unique<TrackingReplay>();
  r->field = bioloc::buildLikelihoodField(map, setup.field);
  r->network = std::make_unique<bioloc::PoseCellNetwork>(r->field, setup.network);
  const std::array<double, 2> sigma = meta.initial_sigma.value_or(std::array{0.3, 0.2});
  r->network->initializeGaussian(*meta.initial_pose, sigma[0], sigma[1]);

  bioloc::carmen::LogReader reader(dir.runLog());
  bool have_odometry = false;
  bioloc::Pose2D last_odometry;
  std::size_t scans = 0;
  while (auto message = reader.next()) {
    const auto* laser = std::get_if<bioloc::carmen::LaserMessage>(&*message);
    if (laser == nullptr) continue;
    // As LocalizationDriver: the motion since the last update, in its robot frame.
    const bioloc::Pose2D motion =
        have_odometry ? bioloc::between(last_odometry, laser->robot_pose) : bioloc::Pose2D{};
    last_odometry = laser->robot_pose;
    have_odometry = true;
    if (scans < warmup) {
      r->network->step(motion, &laser->scan);
      if (++scans == warmup) r->start = r->network->activity();
      continue;
    }
    r->motions.push_back(motion);
    r->scans.push_back(laser->scan);
    if (r->motions.size() == window) break;
  }
  if (r->motions.size() != window) {
    throw std::runtime_error(case_name + ": fewer than " + std::to_string(warmup + window) +
                             " scans");
  }
  double cells = 0.0;
  for (std::size_t k = 0; k < window; ++k) {
    r->network->step(r->motions[k], &r->scans[k]);
    cells += static_cast<double>(r->network->activeCellCount());
  }
  r->mean_cells = cells / static_cast<double>(window);
  return r;
}

}  // namespace bench
