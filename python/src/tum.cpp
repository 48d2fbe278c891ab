// bioloc.read_tum: a TUM trajectory file as the structured array the rest of the module uses.
#include "bioloc/frontend/tum_io.hpp"
#include "common.hpp"

namespace bioloc::python {

void registerTum(py::module_& m) {
  m.def(
      "read_tum",
      [](const py::object& path) {
        const std::string file = pathOf(path);
        Trajectory trajectory;
        {
          py::gil_scoped_release release;
          trajectory = readTum(file);
        }
        return trajectoryToNumpy(trajectory);
      },
      py::arg("path"),
      "Reads a TUM trajectory (stamp x y z qx qy qz qw per line; bioloc reads the planar\n"
      "pose) into a structured array with fields stamp, x, y, yaw, as localize_log returns.\n"
      "Raises InputError naming the file and line for a malformed file.");
}

}  // namespace bioloc::python
