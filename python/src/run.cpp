// bioloc.localize_log: one localization run over a CARMEN log, as `bioloc localize` does.
#include <tbb/global_control.h>

#include <memory>

#include "bioloc/core/error.hpp"
#include "bioloc/core/occupancy_grid.hpp"
#include "bioloc/frontend/localization_run.hpp"
#include "bioloc/frontend/tum_io.hpp"
#include "common.hpp"

namespace bioloc::python {

RunArguments runArguments(const py::object& log, const std::string& method,
                          const std::optional<std::array<double, 3>>& initial_pose,
                          const std::array<double, 2>& initial_sigma, const py::object& landmarks,
                          const py::object& config, const std::string& preset, int threads,
                          const std::optional<std::uint64_t>& seed, const std::string& laser) {
  RunArguments run;
  run.options.method = parseLocalizationMethod(method);
  run.options.config = configFromPython(config, preset, seed);
  if (initial_pose) run.options.initial_pose = poseOf(*initial_pose);
  run.options.initial_sigma = initial_sigma;
  if (!landmarks.is_none()) run.options.landmarks = pathOf(landmarks);
  run.options.laser = parseLaserChoice(laser);
  run.log_path = pathOf(log);
  run.threads = threads;
  return run;
}

LocalizationRunResult runWithoutGil(const OccupancyGrid& map, const RunArguments& run) {
  py::gil_scoped_release release;
  std::unique_ptr<tbb::global_control> control;
  if (run.threads > 0) {
    control = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                    static_cast<std::size_t>(run.threads));
  }
  LocalizationRunResult r = runLocalization(map, run.log_path, run.options);
  sortByStampWarning(r.trajectory);
  return r;
}

void registerRun(py::module_& m) {
  m.def(
      "localize_log",
      [](const std::shared_ptr<OccupancyGrid>& map, const py::object& log,
         const std::string& method, const std::optional<std::array<double, 3>>& initial_pose,
         const std::array<double, 2>& initial_sigma, const py::object& landmarks,
         const py::object& config, const std::string& preset, int threads,
         const std::optional<std::uint64_t>& seed, const std::string& laser) {
        if (!map) throw ConfigError("map must be a bioloc.Map");
        const RunArguments run = runArguments(log, method, initial_pose, initial_sigma, landmarks,
                                              config, preset, threads, seed, laser);
        return trajectoryToNumpy(runWithoutGil(*map, run).trajectory);
      },
      py::arg("map"), py::arg("log_path"), py::arg("method") = "posecell",
      py::arg("initial_pose") = py::none(),
      py::arg("initial_sigma") = std::array<double, 2>{0.3, 0.2}, py::arg("landmarks") = py::none(),
      py::arg("config") = py::none(), py::arg("preset") = "default", py::arg("threads") = 0,
      py::arg("seed") = 0, py::arg("laser") = "auto",
      "Localize along a CARMEN log on map, like `bioloc localize`: returns one pose per laser\n"
      "message as a numpy structured array (stamp, x, y, yaw; float64) in stamp order, the\n"
      "poses the CLI writes. initial_pose (x, y, yaw) with initial_sigma (sxy, syaw); None:\n"
      "global localization. landmarks: a landmarks file for the pose cells' view cells (None:\n"
      "none). config/preset/seed as for Localizer; threads > 0 caps TBB during the run;\n"
      "laser: auto, FLASER, RLASER or ROBOTLASER1.");
}

}  // namespace bioloc::python
