// Parameters from Python: a preset, then a dict (written as YAML for the CLI's loader) or a
// YAML path, then the seed.
#include <unistd.h>
#include <atomic>
#include <filesystem>
#include <string>
#include <system_error>

#include "bioloc/core/error.hpp"
#include "bioloc/io/output_file.hpp"
#include "common.hpp"

namespace bioloc::python {
namespace {

namespace fs = std::filesystem;

// A YAML file that exists while the object lives.
class TemporaryYaml {
 public:
  explicit TemporaryYaml(const std::string& text) {
    static std::atomic<unsigned> counter{0};
    path_ = fs::temp_directory_path() / ("bioloc-python-config-" + std::to_string(::getpid()) +
                                         "-" + std::to_string(counter++) + ".yaml");
    io::writeFileAtomically(path_, text);
  }
  ~TemporaryYaml() {
    std::error_code ignored;
    fs::remove(path_, ignored);
  }
  TemporaryYaml(const TemporaryYaml&) = delete;
  TemporaryYaml& operator=(const TemporaryYaml&) = delete;
  [[nodiscard]] const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

}  // namespace

bool isPath(const py::object& object) {
  return py::isinstance<py::str>(object) || py::hasattr(object, "__fspath__");
}

std::string pathOf(const py::object& object) {
  return py::str(py::module_::import("os").attr("fspath")(object)).cast<std::string>();
}

LocalizationConfig configFromPython(const py::object& config, const std::string& preset,
                                    const std::optional<std::uint64_t>& seed) {
  LocalizationConfig result = localizationPreset(preset);
  if (config.is_none()) {
    // the preset alone
  } else if (isPath(config)) {
    applyConfigYaml(pathOf(config), result);
  } else if (py::isinstance<py::dict>(config)) {
    // JSON is YAML: one key per line, so errors can name the line.
    const std::string text =
        py::str(py::module_::import("json").attr("dumps")(config, py::arg("indent") = 2))
            .cast<std::string>() +
        "\n";
    const TemporaryYaml file(text);
    try {
      applyConfigYaml(file.path(), result);
    } catch (const InputError& e) {
      // Name the dict, not the temporary file.
      std::string what = e.what();
      const std::string prefix =
          e.source() + (e.line() == 0 ? ": " : ":" + std::to_string(e.line()) + ": ");
      if (what.rfind(prefix, 0) == 0) what = what.substr(prefix.size());
      throw InputError("config", e.line(), what);
    }
  } else {
    throw ConfigError("config must be None, a dict of sections or a YAML path, not " +
                      py::str(py::type::of(config).attr("__name__")).cast<std::string>());
  }
  if (seed) {
    result.mcl.seed = *seed;
    result.posecell.network.seed = *seed;
  }
  return result;
}

py::array trajectoryToNumpy(const Trajectory& trajectory) {
  py::array_t<TrajectoryRow> out(static_cast<py::ssize_t>(trajectory.size()));
  auto a = out.mutable_unchecked<1>();
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    const StampedPose& p = trajectory[i];
    a(static_cast<py::ssize_t>(i)) = TrajectoryRow{p.stamp, p.pose.x, p.pose.y, p.pose.theta};
  }
  return out;
}

}  // namespace bioloc::python
