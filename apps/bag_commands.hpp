#pragma once

// ROS bags in the CLI: the options that choose a bag's topics, frames and projection (shared
// by `convert bag` and `localize --bag`), and the bag parts of `localize` and `info`, kept
// here so that those commands only call in.

#include <filesystem>
#include <string>
#include <vector>

#include "bioloc/frontend/localization_run.hpp"
#include "bioloc/frontend/rosbag_reader.hpp"
#include "bioloc/core/occupancy_grid.hpp"

namespace CLI {
class App;
}

namespace bioloc::cli {

class CommandFiles;

/// @brief A bag and where its scans, odometry and mount come from, as given on the command line.
struct BagOptions {
  std::string bag;                  ///< the bag file (empty: none given)
  BagSource source;                 ///< topics, frames, projection
  std::vector<double> sensor_pose;  ///< --sensor-pose X,Y,Z,ROLL,PITCH,YAW, or empty

  /// @brief The BagSource with --sensor-pose applied; checked (validateBagSource).
  [[nodiscard]] BagSource checkedSource() const;
};

/// @brief Adds --scan-topic, --cloud-topic, --odom-topic, --odom-frame, --base-frame,
/// --tf-static-topic, --sensor-pose and the --cloud-* projection options to `sub`.
void addBagSourceOptions(CLI::App* sub, BagOptions& options);

/// @brief The footer text that explains those options, for a command's --help.
std::string bagSourceHelp();

/// @brief `localize --bag`: adds --bag and the source options to the localize command.
void addLocalizeBagOptions(CLI::App* localize, BagOptions& options);

/// @brief `localize --bag`: notes the bag as an input, checks the options (before the map
/// is loaded).
void checkLocalizeBag(const BagOptions& options, CommandFiles& files);

/// @brief `localize --bag`: runs the localizer along the bag and prints what the bag reader
/// skipped (scans without odometry) and the mount it used.
LocalizationRunResult runLocalizeBag(const OccupancyGrid& map, const BagOptions& options,
                                     const LocalizationRunOptions& run);

/// @brief Whether `info` should treat `path` as a bag (.bag).
bool isBagPath(const std::filesystem::path& path);

/// @brief `info FILE.bag`: topics, types, message counts and rates.
void printBagInfo(const std::filesystem::path& bag);

}  // namespace bioloc::cli
