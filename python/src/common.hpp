#pragma once
// Shared declarations of the bioloc._core bindings: one register function per concept, and
// the conversions between Python objects and bioloc types that several of them need.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "bioloc/core/pose2d.hpp"
#include "bioloc/core/trajectory.hpp"
#include "bioloc/frontend/localization_config.hpp"
#include "bioloc/frontend/localization_run.hpp"

namespace bioloc::python {

namespace py = pybind11;

/// One row of a trajectory as numpy sees it: the fields stamp, x, y, yaw (float64).
struct TrajectoryRow {
  double stamp;
  double x;
  double y;
  double yaw;
};

void registerErrors(py::module_& m);
void registerMap(py::module_& m);
void registerLocalizer(py::module_& m);
void registerLogs(py::module_& m);
void registerRun(py::module_& m);
void registerStudyRun(py::module_& m);
void registerEvaluate(py::module_& m);
void registerCloud(py::module_& m);
void registerTum(py::module_& m);
void registerOutput(py::module_& m);

/// The preset, then `config` (None, a dict of sections like the --config YAML, or a path to
/// such a YAML file), then `seed` (None: keep the configuration's seeds).
LocalizationConfig configFromPython(const py::object& config, const std::string& preset,
                                    const std::optional<std::uint64_t>& seed);

/// The arguments localize_log and run_localization share, as the run they describe.
struct RunArguments {
  LocalizationRunOptions options;
  std::string log_path;
  int threads = 0;  ///< > 0: TBB's cap during the run
};

/// The run options of localize_log's keyword arguments (checked: ConfigError, InputError).
RunArguments runArguments(const py::object& log, const std::string& method,
                          const std::optional<std::array<double, 3>>& initial_pose,
                          const std::array<double, 2>& initial_sigma, const py::object& landmarks,
                          const py::object& config, const std::string& preset, int threads,
                          const std::optional<std::uint64_t>& seed, const std::string& laser);

/// runLocalization with the GIL released and TBB capped per `threads`, its trajectory in
/// stamp order (as `bioloc localize` writes it).
LocalizationRunResult runWithoutGil(const OccupancyGrid& map, const RunArguments& run);

/// A trajectory as a numpy structured array (stamp, x, y, yaw).
py::array trajectoryToNumpy(const Trajectory& trajectory);
/// A structured array or anything with fields stamp, x, y, yaw; or a TUM path (readTum).
Trajectory trajectoryFromPython(const py::object& object);

/// Whether `object` is a str or an os.PathLike.
bool isPath(const py::object& object);
/// The file system path of a str or os.PathLike.
std::string pathOf(const py::object& object);

inline Pose2D poseOf(const std::array<double, 3>& p) { return {p[0], p[1], p[2]}; }
inline py::tuple tupleOf(const Pose2D& p) { return py::make_tuple(p.x, p.y, p.theta); }

}  // namespace bioloc::python
