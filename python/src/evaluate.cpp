// bioloc.evaluate: the report `bioloc evaluate --json` writes, as Python objects.
#include "bioloc/core/error.hpp"
#include "bioloc/core/evaluation.hpp"
#include "bioloc/frontend/case_directory.hpp"
#include "bioloc/frontend/evaluation_json.hpp"
#include "bioloc/frontend/tum_io.hpp"
#include "common.hpp"

namespace bioloc::python {

Trajectory trajectoryFromPython(const py::object& object) {
  if (isPath(object)) {
    const std::string path = pathOf(object);
    py::gil_scoped_release release;
    return readTum(path);
  }
  const py::module_ np = py::module_::import("numpy");
  const py::object array = np.attr("asarray")(object);
  const py::object names = array.attr("dtype").attr("names");
  if (names.is_none()) {
    throw ConfigError(
        "a trajectory must be a TUM path or a structured array with fields "
        "stamp, x, y, yaw");
  }
  using Column = py::array_t<double, py::array::c_style | py::array::forcecast>;
  const auto stamp = py::object(array[py::str("stamp")]).cast<Column>();
  const auto x = py::object(array[py::str("x")]).cast<Column>();
  const auto y = py::object(array[py::str("y")]).cast<Column>();
  const auto yaw = py::object(array[py::str("yaw")]).cast<Column>();
  Trajectory out(static_cast<std::size_t>(stamp.size()));
  for (py::ssize_t i = 0; i < stamp.size(); ++i) {
    out[static_cast<std::size_t>(i)] = {stamp.data()[i], {x.data()[i], y.data()[i], yaw.data()[i]}};
  }
  return out;
}

void registerEvaluate(py::module_& m) {
  m.def(
      "evaluate",
      [](const py::object& estimate, const py::object& groundtruth, const py::object& meta,
         double tolerance, double threshold, double hold) {
        const Trajectory est = trajectoryFromPython(estimate);
        const Trajectory truth = trajectoryFromPython(groundtruth);
        std::vector<double> kidnaps;
        if (isPath(meta)) {
          kidnaps = readCaseMeta(pathOf(meta)).kidnaps;
        } else if (!meta.is_none()) {
          kidnaps = meta.cast<std::vector<double>>();
        }
        EvaluationParams params;
        params.association_tolerance = tolerance;
        params.error_threshold = threshold;
        params.hold_time = hold;
        std::string text;
        {
          py::gil_scoped_release release;
          text = evaluationToJson(evaluate(est, truth, kidnaps, params)).dump();
        }
        return py::module_::import("json").attr("loads")(text);
      },
      py::arg("estimate"), py::arg("groundtruth"), py::arg("meta") = py::none(),
      py::arg("tolerance") = EvaluationParams{}.association_tolerance,
      py::arg("threshold") = EvaluationParams{}.error_threshold,
      py::arg("hold") = EvaluationParams{}.hold_time,
      "Score an estimated trajectory against ground truth: the dict `bioloc evaluate --json`\n"
      "writes (whole_run, after_convergence, convergence, kidnaps, unmatched,\n"
      "missing_groundtruth, coverage). estimate and groundtruth: TUM paths or structured\n"
      "arrays (stamp, x, y, yaw); meta: a case's meta.json (its kidnap times), a list of\n"
      "kidnap times, or None. tolerance (s), threshold (m), hold (s): the CLI's --tolerance,\n"
      "--threshold, --hold.");
}

}  // namespace bioloc::python
