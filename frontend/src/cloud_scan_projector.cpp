#include "bioloc/frontend/cloud_scan_projector.hpp"

namespace bioloc {

CloudScanProjector::CloudScanProjector(const CloudProjectionParams& params) : params_(params) {
  // projectCloud() runs the same check on every cloud: the projector and `project-scan`
  // cannot disagree on what is valid.
  checkProjection(params_);
}

LaserScan CloudScanProjector::project(const Cloud3D& cloud, double stamp) {
  LaserScan scan = projectCloud(cloud, params_, &stats_);
  scan.stamp = stamp;
  return scan;
}

}  // namespace bioloc
