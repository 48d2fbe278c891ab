// What the study engine (bioloc.study) needs beyond localize_log: a run together with its
// costs (the counts and timings `bioloc compare` reports), the effective parameters of a
// configuration (to validate a spec's overrides before any run and to hash them into run
// ids), and the library's version.
#include "bioloc/core/error.hpp"
#include "bioloc/core/occupancy_grid.hpp"
#include "bioloc/frontend/localization_run.hpp"
#include "bioloc/frontend/tum_io.hpp"
#include "common.hpp"

#ifndef BIOLOC_VERSION
#error "BIOLOC_VERSION must be defined by the build (python/CMakeLists.txt)"
#endif

namespace bioloc::python {

void registerStudyRun(py::module_& m) {
  m.attr("version") = BIOLOC_VERSION;

  m.def(
      "run_localization",
      [](const std::shared_ptr<OccupancyGrid>& map, const py::object& log,
         const std::string& method, const std::optional<std::array<double, 3>>& initial_pose,
         const std::array<double, 2>& initial_sigma, const py::object& landmarks,
         const py::object& config, const std::string& preset, int threads,
         const std::optional<std::uint64_t>& seed, const std::string& laser,
         const py::object& estimate_path) {
        if (!map) throw ConfigError("map must be a bioloc.Map");
        const RunArguments run = runArguments(log, method, initial_pose, initial_sigma, landmarks,
                                              config, preset, threads, seed, laser);
        const std::optional<std::string> estimate =
            estimate_path.is_none() ? std::nullopt
                                    : std::optional<std::string>(pathOf(estimate_path));
        const LocalizationRunResult r = runWithoutGil(*map, run);
        // The TUM file `bioloc localize` would write: scoring it gives the CLI's numbers.
        if (estimate) {
          py::gil_scoped_release release;
          writeTum(*estimate, r.trajectory);
        }
        py::dict out;
        out["trajectory"] = trajectoryToNumpy(r.trajectory);
        out["scans"] = r.scans;
        out["updates"] = r.updates;
        out["odometry_messages"] = r.odometry_messages;
        out["wall_s"] = r.wall_seconds;
        out["setup_s"] = r.setup_seconds;
        out["update_s"] = r.update_seconds;
        out["reinitializations"] = r.reinitializations;
        out["skipped_laser_messages"] = r.skipped_laser_messages;
        out["view_cells"] = r.view_cells;
        out["landmark_extractions"] = r.view_cell_stats.extractions;
        out["landmark_recognitions"] = r.view_cell_stats.recognitions;
        out["injections"] = r.view_cell_stats.injections;
        out["map_searches"] = r.map_searches;
        out["map_search_injections"] = r.map_search_injections;
        return out;
      },
      py::arg("map"), py::arg("log_path"), py::arg("method") = "posecell",
      py::arg("initial_pose") = py::none(),
      py::arg("initial_sigma") = std::array<double, 2>{0.3, 0.2}, py::arg("landmarks") = py::none(),
      py::arg("config") = py::none(), py::arg("preset") = "default", py::arg("threads") = 0,
      py::arg("seed") = 0, py::arg("laser") = "auto", py::arg("estimate_path") = py::none(),
      "The run localize_log makes (same arguments, same poses), with its costs. estimate_path:\n"
      "also write the poses there as TUM, byte for byte what `bioloc localize` writes.\n"
      "Returns a dict with\n"
      "trajectory (the structured array localize_log returns), scans, updates,\n"
      "odometry_messages, wall_s (whole run, reading the log included), setup_s (grids and\n"
      "initialization), update_s (inside the localizer's updates), reinitializations,\n"
      "skipped_laser_messages, view_cells, landmark_extractions, landmark_recognitions,\n"
      "injections, map_searches and map_search_injections: the figures `bioloc compare`\n"
      "writes into results.json.");

  m.def(
      "config_yaml",
      [](const py::object& config, const std::string& preset) {
        return configToYaml(configFromPython(config, preset, std::nullopt));
      },
      py::arg("config") = py::none(), py::arg("preset") = "default",
      "The whole configuration a preset plus config (None, a dict of sections or a YAML\n"
      "path) gives, as the YAML `bioloc localize --dump-config` prints. Raises ConfigError for\n"
      "an unknown preset and InputError (naming `config` and the key as section.key) for an\n"
      "unknown parameter or a value out of its range, without running anything.");
}

}  // namespace bioloc::python
