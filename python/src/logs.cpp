// bioloc.read_log (the laser messages of a CARMEN log) and bioloc.relative_motion.
#include <algorithm>
#include <variant>

#include "bioloc/frontend/carmen_reader.hpp"
#include "common.hpp"

namespace bioloc::python {

void registerLogs(py::module_& m) {
  m.def(
      "read_log",
      [](const py::object& path) {
        carmen::LogReader reader(pathOf(path));
        py::list out;
        while (true) {
          std::optional<carmen::Message> message;
          {
            py::gil_scoped_release release;
            message = reader.next();
          }
          if (!message) break;
          const auto* laser = std::get_if<carmen::LaserMessage>(&*message);
          if (laser == nullptr) continue;
          const LaserScan& s = laser->scan;
          py::array_t<float> ranges(static_cast<py::ssize_t>(s.ranges.size()));
          std::copy(s.ranges.begin(), s.ranges.end(), ranges.mutable_data());
          py::dict d;
          d["type"] = std::string(carmen::laserTypeName(laser->type));
          d["stamp"] = s.stamp;
          d["odometry"] = tupleOf(laser->robot_pose);
          d["ranges"] = ranges;
          d["angle_min"] = s.angle_min;
          d["angle_increment"] = s.angle_increment;
          d["range_min"] = s.range_min;
          d["range_max"] = s.range_max;
          d["sensor_offset"] = tupleOf(s.sensor_offset);
          out.append(d);
        }
        return out;
      },
      py::arg("path"),
      "The laser messages (FLASER, RLASER, ROBOTLASER1) of a CARMEN log (.log, .clf, .gz) as\n"
      "a list of dicts: type, stamp (ipc, s), odometry (x, y, yaw of the odometry at the\n"
      "scan), ranges (float32 numpy, m), angle_min, angle_increment (rad), range_min,\n"
      "range_max (m) and sensor_offset (x, y, yaw in the robot frame). Raises InputError\n"
      "'file:line: what' for a bad line.");
  m.def(
      "relative_motion",
      [](const std::array<double, 3>& from, const std::array<double, 3>& to) {
        return tupleOf(between(poseOf(from), poseOf(to)));
      },
      py::arg("from_pose"), py::arg("to_pose"),
      "The motion (dx, dy, dyaw) from odometry pose from_pose to to_pose, in from_pose's\n"
      "frame: what Localizer.update takes, computed exactly as localize_log does.");
}

}  // namespace bioloc::python
