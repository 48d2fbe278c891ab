#pragma once

#include <Eigen/Core>
#include <vector>

#include "bioloc/core/laser_scan.hpp"

namespace bioloc {

/// @brief What one scan looks like to the local view cells: a sparse set of corner points.
///
/// Corners are in the robot frame (the scan's sensor offset already applied), metres, so a
/// landmark recorded with one LiDAR mounting can be matched against another.
struct Landmark {
  std::vector<Eigen::Vector2f> corners;
};

/// @brief Turns a scan into a landmark (the frontend implements it with PCL).
///
/// The core only needs the corners; keeping the extractor behind this interface keeps PCL
/// out of core/.
class LandmarkExtractor {
 public:
  virtual ~LandmarkExtractor() = default;
  /// @brief The landmark of one scan; no corners when the scan shows none.
  [[nodiscard]] virtual Landmark extract(const LaserScan& scan) const = 0;
};

}  // namespace bioloc
