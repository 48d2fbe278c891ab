// bioloc.Localizer and bioloc.Estimate: a localizer fed one scan at a time.
#include <tbb/global_control.h>

#include <memory>
#include <stdexcept>

#include "bioloc/core/error.hpp"
#include "bioloc/core/laser_scan.hpp"
#include "bioloc/core/map_localizer.hpp"
#include "bioloc/core/occupancy_grid.hpp"
#include "bioloc/frontend/view_cell_attachment.hpp"
#include "common.hpp"

namespace bioloc::python {
namespace {

// A localizer with what it needs kept alive: the map, the grids, and the thread cap.
class PyLocalizer {
 public:
  PyLocalizer(std::shared_ptr<OccupancyGrid> map, const std::string& method,
              const py::object& config, const std::string& preset, int threads,
              const std::optional<std::uint64_t>& seed, const py::object& landmarks)
      : map_(std::move(map)) {
    if (!map_) throw ConfigError("map must be a bioloc.Map");
    if (threads > 0) {
      control_ = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                       static_cast<std::size_t>(threads));
    }
    const LocalizationConfig c = configFromPython(config, preset, seed);
    const LocalizationMethod m = parseLocalizationMethod(method);
    std::optional<std::filesystem::path> marks;
    if (!landmarks.is_none()) marks = pathOf(landmarks);
    py::gil_scoped_release release;
    localizer_ = makeLocalizer(m, c, *map_);
    if (marks) attachViewCells(*localizer_, *marks, c.posecell.viewcells);
  }

  void initialize(const std::array<double, 3>& pose, const std::array<double, 2>& sigma) {
    py::gil_scoped_release release;
    localizer_->initializeGaussian(poseOf(pose), sigma[0], sigma[1]);
  }

  void initializeGlobal() {
    py::gil_scoped_release release;
    localizer_->initializeGlobal();
  }

  PoseEstimate update(const std::array<double, 3>& motion,
                      const py::array_t<float, py::array::c_style | py::array::forcecast>& ranges,
                      double angle_min, double angle_increment, double range_max, double range_min,
                      double stamp, const std::array<double, 3>& sensor_offset) {
    if (ranges.ndim() != 1) throw ConfigError("ranges must be a 1-D array");
    LaserScan scan;
    scan.stamp = stamp;
    scan.angle_min = angle_min;
    scan.angle_increment = angle_increment;
    scan.range_min = range_min;
    scan.range_max = range_max;
    scan.sensor_offset = poseOf(sensor_offset);
    scan.ranges.assign(ranges.data(), ranges.data() + ranges.size());
    py::gil_scoped_release release;
    return localizer_->update(poseOf(motion), scan);
  }

  [[nodiscard]] PoseEstimate estimate() const { return localizer_->estimate(); }
  [[nodiscard]] std::size_t reinitializations() const { return localizer_->reinitializations(); }
  [[nodiscard]] const UpdateGate& gate() const { return localizer_->gate(); }

 private:
  std::shared_ptr<OccupancyGrid> map_;
  std::unique_ptr<tbb::global_control> control_;
  std::unique_ptr<MapLocalizer> localizer_;
};

}  // namespace

void registerLocalizer(py::module_& m) {
  py::class_<PoseEstimate>(m, "Estimate", "A localizer's belief summarised as one pose.")
      .def_property_readonly(
          "pose", [](const PoseEstimate& e) { return tupleOf(e.pose); },
          "(x, y, yaw): metres, metres, radians.")
      .def_property_readonly(
          "covariance",
          [](const PoseEstimate& e) {
            py::array_t<double> out({3, 3});
            auto a = out.mutable_unchecked<2>();
            for (int i = 0; i < 3; ++i)
              for (int j = 0; j < 3; ++j) a(i, j) = e.covariance(i, j);
            return out;
          },
          "3x3 numpy covariance of (x, y, yaw), m² and rad².")
      .def_readonly("confidence", &PoseEstimate::confidence,
                    "Share of the belief supporting this pose, in [0, 1].")
      .def_property_readonly(
          "status", [](const PoseEstimate& e) { return std::string(statusName(e.status)); },
          "'initializing', 'tracking', 'ambiguous' or 'lost' (docs/CONFIDENCE.md).")
      .def_readonly("hypothesis_count", &PoseEstimate::hypothesis_count,
                    "Distinct poses holding a real share of the belief.")
      .def_property_readonly(
          "hypotheses",
          [](const PoseEstimate& e) {
            py::list out;
            for (const Hypothesis& h : e.hypotheses) {
              out.append(py::make_tuple(h.pose.x, h.pose.y, h.pose.theta, h.weight));
            }
            return out;
          },
          "The heaviest distinct poses, heaviest first: [(x, y, yaw, weight), ...].")
      .def_readonly("fit", &PoseEstimate::fit,
                    "The scan's fit to the map at pose: mean likelihood-field value, 0..1.")
      .def("__repr__", [](const PoseEstimate& e) {
        return "<bioloc.Estimate pose=(" + std::to_string(e.pose.x) + ", " +
               std::to_string(e.pose.y) + ", " + std::to_string(e.pose.theta) +
               ") confidence=" + std::to_string(e.confidence) +
               " status=" + std::string(statusName(e.status)) + ">";
      });

  py::class_<PyLocalizer>(
      m, "Localizer",
      "A pose-cell network or MCL localizer on a map, fed one scan at a time.\n\n"
      "Localizer(map, method='posecell', config=None, preset='default', threads=0, seed=0,\n"
      "          landmarks=None)\n"
      "config: None, a dict of sections (posecell, viewcells, mcl) like the --config YAML, or\n"
      "a YAML path; applied over the preset. threads > 0 caps TBB's threads while the object\n"
      "lives. seed (None keeps the configuration's) seeds both methods. landmarks: a\n"
      "landmarks file for the pose cells' local view cells.")
      .def(py::init<std::shared_ptr<OccupancyGrid>, const std::string&, const py::object&,
                    const std::string&, int, const std::optional<std::uint64_t>&,
                    const py::object&>(),
           py::arg("map"), py::arg("method") = "posecell", py::arg("config") = py::none(),
           py::arg("preset") = "default", py::arg("threads") = 0, py::arg("seed") = 0,
           py::arg("landmarks") = py::none())
      .def("initialize", &PyLocalizer::initialize, py::arg("pose"),
           py::arg("sigma") = std::array<double, 2>{0.3, 0.2},
           "Start around pose (x, y, yaw) with standard deviations sigma (sxy m, syaw rad).")
      .def("initialize_global", &PyLocalizer::initializeGlobal,
           "Start with the belief spread over all free space (global localization).")
      .def("update", &PyLocalizer::update, py::arg("motion"), py::arg("ranges"),
           py::arg("angle_min"), py::arg("angle_increment"), py::arg("range_max"),
           py::arg("range_min") = 0.0, py::arg("stamp") = 0.0,
           py::arg("sensor_offset") = std::array<double, 3>{0.0, 0.0, 0.0},
           "One filter step: move by motion (dx, dy, dyaw) in the robot frame of the previous\n"
           "update (see relative_motion), then weigh against the scan (ranges: float32 metres,\n"
           "one per beam from angle_min by angle_increment). Every call updates: no gate is\n"
           "applied (see gate). Before any initialize call it starts globally, as in C++.\n"
           "Returns the Estimate.")
      .def("estimate", &PyLocalizer::estimate, "The current Estimate.")
      .def_property_readonly(
          "gate",
          [](const PyLocalizer& l) {
            return py::make_tuple(l.gate().min_distance, l.gate().min_angle);
          },
          "(min_distance m, min_angle rad): the motion localize_log waits for between\n"
          "updates with this method and configuration; (0, 0) means every scan.")
      .def_property_readonly("reinitializations", &PyLocalizer::reinitializations,
                             "Times the belief was spread over the free space again.");
}

}  // namespace bioloc::python
