// bioloc.project_cloud: a 3D LiDAR cloud to the planar scan Localizer.update takes.
#include <cmath>
#include <numbers>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/cloud_scan_projector.hpp"
#include "common.hpp"

namespace bioloc::python {
namespace {

using FloatPoints = py::array_t<float, py::array::c_style | py::array::forcecast>;

Cloud3D cloudOf(const FloatPoints& points) {
  if (points.ndim() != 2 || points.shape(1) != 3) {
    throw ConfigError("points must be an N x 3 array of x, y, z (metres, sensor frame)");
  }
  const auto view = points.unchecked<2>();
  Cloud3D cloud(static_cast<std::size_t>(points.shape(0)));
  for (py::ssize_t i = 0; i < points.shape(0); ++i) {
    cloud[static_cast<std::size_t>(i)] = {view(i, 0), view(i, 1), view(i, 2)};
  }
  return cloud;
}

py::array_t<float> projectCloudToRanges(const FloatPoints& points, double z_min, double z_max,
                                        int beams, double angle_min, double angle_max,
                                        double range_min, double range_max,
                                        const std::array<double, 6>& mount, double voxel_size,
                                        bool remove_ground) {
  CloudProjectionParams p;
  p.z_min = z_min;
  p.z_max = z_max;
  p.binning = {beams, angle_min, angle_max, range_min, range_max};
  p.mount = {mount[0], mount[1], mount[2], mount[3], mount[4], mount[5]};
  p.voxel_size = voxel_size;
  p.ground.enabled = remove_ground;
  CloudScanProjector projector(p);
  const Cloud3D cloud = cloudOf(points);
  LaserScan scan;
  {
    py::gil_scoped_release release;
    scan = projector.project(cloud);
  }
  py::array_t<float> out(static_cast<py::ssize_t>(scan.ranges.size()));
  std::copy(scan.ranges.begin(), scan.ranges.end(), out.mutable_data());
  return out;
}

}  // namespace

void registerCloud(py::module_& m) {
  m.def("project_cloud", &projectCloudToRanges, py::arg("points"), py::arg("z_min"),
        py::arg("z_max"), py::arg("beams") = 360, py::arg("angle_min") = -std::numbers::pi,
        py::arg("angle_max") = std::numbers::pi, py::arg("range_min") = 0.1,
        py::arg("range_max") = 30.0,
        py::arg("mount") = std::array<double, 6>{0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
        py::arg("voxel_size") = 0.0, py::arg("remove_ground") = false,
        "Projects a 3D cloud (N x 3 float array, sensor frame) to a planar scan, as\n"
        "`bioloc project-scan` does: mount (x, y, z, roll, pitch, yaw) into the robot frame,\n"
        "optional RANSAC ground removal, keep z in [z_min, z_max], optional voxel grid, then\n"
        "the nearest return in each of `beams` equal bearing bins over [angle_min, angle_max].\n"
        "Returns float32 ranges (NaN: no return). Beam i's bearing is the centre of its bin:\n"
        "pass angle_min + increment / 2 and increment = (angle_max - angle_min) / beams to\n"
        "Localizer.update. Raises ConfigError for bad options.");
}

}  // namespace bioloc::python
