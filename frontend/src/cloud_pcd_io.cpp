// The only translation unit that includes PCL's I/O headers.
#include <pcl/PCLPointCloud2.h>
#include <pcl/common/io.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <stdexcept>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/cloud_io.hpp"
#include "cloud_pcd_header.hpp"

namespace bioloc {

Cloud3D readPcd(const std::filesystem::path& path) {
  const std::string name = path.string();
  // PCL's reader crashes on some malformed files: it only sees files that pass this check.
  const detail::PcdLayout layout = detail::checkPcdFile(path);
  if (layout.points == 0) return {};
  if (layout.data == "binary") {
    // Decoded by the check itself: PCL's binary reader segfaults on some files whose
    // header and size are valid (found by fuzzing).
    Cloud3D cloud;
    cloud.reserve(layout.points);
    for (std::size_t i = 0; i < layout.points; ++i) {
      cloud.emplace_back(layout.binary_xyz[3 * i], layout.binary_xyz[3 * i + 1],
                         layout.binary_xyz[3 * i + 2]);
    }
    return cloud;
  }
  pcl::PCDReader reader;
  pcl::PCLPointCloud2 blob;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  int version = 0;
  // PCL reports its reason on stderr; the error here names the file for the caller.
  if (reader.read(name, blob, origin, orientation, version) < 0) {
    throw InputError(name, "not a readable PCD file (see PCL's message above)");
  }
  if (static_cast<std::size_t>(blob.width) * blob.height != layout.points) {
    throw InputError(name, "PCL read another number of points than the header promises");
  }
  pcl::PointCloud<pcl::PointXYZ> points;
  pcl::fromPCLPointCloud2(blob, points);
  Cloud3D cloud;
  cloud.reserve(points.size());
  for (const pcl::PointXYZ& p : points) cloud.emplace_back(p.x, p.y, p.z);
  return cloud;
}

void writePcd(const std::filesystem::path& path, const Cloud3D& cloud) {
  if (cloud.empty()) {
    // PCL refuses to write a cloud without points.
    throw std::invalid_argument(path.string() + ": PCL cannot write an empty cloud");
  }
  pcl::PointCloud<pcl::PointXYZ> points;
  points.reserve(cloud.size());
  for (const Eigen::Vector3f& p : cloud) points.emplace_back(p.x(), p.y(), p.z());
  points.width = static_cast<std::uint32_t>(points.size());
  points.height = 1;
  points.is_dense = false;
  if (pcl::io::savePCDFileBinary(path.string(), points) < 0) {
    throw std::runtime_error(path.string() + ": cannot write PCD file");
  }
}

}  // namespace bioloc
