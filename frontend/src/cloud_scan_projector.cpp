#include "bioloc/frontend/cloud_scan_projector.hpp"

namespace bioloc {

CloudScanProjector::CloudScanProjector(const CloudProjectionParams& params) : params_(params) {
  // An empty cloud runs every parameter check of the projection itself, so the projector
  // and `project-scan` can never disagree on what is valid.
  (void)projectCloud(Cloud3D{}, params_);
}

LaserScan CloudScanProjector::project(const Cloud3D& cloud, double stamp) {
  LaserScan scan = projectCloud(cloud, params_, &stats_);
  scan.stamp = stamp;
  return scan;
}

}  // namespace bioloc
