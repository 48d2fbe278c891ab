// bioloc.evaluate: the report `bioloc evaluate --json` writes, as Python objects.
#include "bioloc/core/error.hpp"
#include "bioloc/core/evaluation.hpp"
#include "bioloc/core/status_evaluation.hpp"
#include "bioloc/frontend/case_directory.hpp"
#include "bioloc/frontend/cue_visibility.hpp"
#include "bioloc/frontend/evaluation_json.hpp"
#include "bioloc/frontend/status_log.hpp"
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

namespace {

/// What meta= gives: the kidnap times, and with a meta.json the cue intervals.
struct MetaInput {
  std::vector<double> kidnaps;
  std::optional<std::vector<TimeInterval>> cue_visible;
};

MetaInput metaFromPython(const py::object& meta) {
  MetaInput out;
  if (isPath(meta)) {
    const std::string path = pathOf(meta);
    CaseMeta parsed = readCaseMeta(path);
    out.cue_visible = cueVisibility(parsed, path);
    out.kidnaps = std::move(parsed.kidnaps);
  } else if (!meta.is_none()) {
    out.kidnaps = meta.cast<std::vector<double>>();
  }
  return out;
}

/// The status and hypotheses files `localize --status/--hypotheses` wrote, checked against
/// the estimate as `bioloc evaluate --status` checks them.
StatusEvaluationInput statusInput(const py::object& status, const py::object& hypotheses,
                                  const py::object& estimate_object, const Trajectory& estimate,
                                  const MetaInput& meta) {
  if (!isPath(status)) throw ConfigError("status must be the path of a status file");
  if (!hypotheses.is_none() && !isPath(hypotheses)) {
    throw ConfigError("hypotheses must be the path of a hypotheses file");
  }
  StatusEvaluationInput in =
      readStatusInput(estimate, isPath(estimate_object) ? pathOf(estimate_object) : "the estimate",
                      pathOf(status), hypotheses.is_none() ? std::string() : pathOf(hypotheses));
  in.kidnaps = meta.kidnaps;
  in.cue_visible = meta.cue_visible;
  return in;
}

}  // namespace

void registerEvaluate(py::module_& m) {
  m.def(
      "evaluate",
      [](const py::object& estimate, const py::object& groundtruth, const py::object& meta,
         double tolerance, double threshold, double hold, const py::object& status,
         const py::object& hypotheses) {
        const Trajectory est = trajectoryFromPython(estimate);
        const Trajectory truth = trajectoryFromPython(groundtruth);
        const MetaInput meta_input = metaFromPython(meta);
        std::optional<StatusEvaluationInput> status_input;
        if (!status.is_none()) {
          status_input = statusInput(status, hypotheses, estimate, est, meta_input);
        } else if (!hypotheses.is_none()) {
          throw ConfigError("hypotheses= needs status= (the hypotheses are scored with it)");
        }
        EvaluationParams params;
        params.association_tolerance = tolerance;
        params.error_threshold = threshold;
        params.hold_time = hold;
        std::string text;
        {
          py::gil_scoped_release release;
          nlohmann::json json = evaluationToJson(evaluate(est, truth, meta_input.kidnaps, params));
          if (status_input) {
            StatusEvaluationParams status_params;
            status_params.association_tolerance = tolerance;
            json["status"] = statusToJson(evaluateStatus(est, truth, *status_input, status_params));
          }
          text = json.dump();
        }
        return py::module_::import("json").attr("loads")(text);
      },
      py::arg("estimate"), py::arg("groundtruth"), py::arg("meta") = py::none(),
      py::arg("tolerance") = EvaluationParams{}.association_tolerance,
      py::arg("threshold") = EvaluationParams{}.error_threshold,
      py::arg("hold") = EvaluationParams{}.hold_time, py::arg("status") = py::none(),
      py::arg("hypotheses") = py::none(),
      "Score an estimated trajectory against ground truth: the dict `bioloc evaluate --json`\n"
      "writes (whole_run, after_convergence, convergence, kidnaps, unmatched,\n"
      "missing_groundtruth, coverage). estimate and groundtruth: TUM paths or structured\n"
      "arrays (stamp, x, y, yaw); meta: a case's meta.json (its kidnap times), a list of\n"
      "kidnap times, or None. tolerance (s), threshold (m), hold (s): the CLI's --tolerance,\n"
      "--threshold, --hold. status, hypotheses: the files `bioloc localize --status\n"
      "--hypotheses` wrote for this estimate; with them the dict has the \"status\" entry of\n"
      "`bioloc evaluate --status --json` (confidently wrong share, NEES, kidnap detection).");
}

}  // namespace bioloc::python
