// bioloc.write_file: the CLI's output module for Python's files (figures, study tables), so
// that they too never replace an input, a device or a FIFO, and appear whole or not at all.
#include <string>

#include "bioloc/io/output_file.hpp"
#include "common.hpp"

namespace bioloc::python {

void registerOutput(py::module_& m) {
  m.def(
      "write_file",
      [](const py::object& path, const py::bytes& data) {
        const std::string target = pathOf(path);
        std::string bytes = data;
        py::gil_scoped_release release;
        io::writeFileAtomically(target, bytes);
      },
      py::arg("path"), py::arg("data"),
      "Write `data` (bytes) to `path` as every bioloc command writes its files: into a\n"
      "temporary file beside it, every write checked, fsync'ed, then renamed over the\n"
      "target, so a crash leaves the old file or the new one. A device, a FIFO or a\n"
      "directory is refused (InputError, naming the path); a path ending in .gz is\n"
      "gzip-compressed. Failed writes raise RuntimeError naming the file.");
}

}  // namespace bioloc::python
