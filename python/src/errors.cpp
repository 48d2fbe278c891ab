// bioloc.InputError and bioloc.ConfigError (both ValueErrors), with the CLI's one-line
// messages.
#include <pybind11/pybind11.h>

#include "bioloc/core/error.hpp"
#include "common.hpp"

namespace bioloc::python {

void registerErrors(py::module_& m) {
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  input_error.doc() =
      "Bad input data or a refused output path: a file that cannot be read, parsed or "
      "trusted. The message names the file (and the line), like the CLI's.";
  static py::exception<ConfigError> config_error(m, "ConfigError", PyExc_ValueError);
  config_error.doc() =
      "A parameter or argument outside its valid range (a usage error), with the CLI's "
      "message naming the parameter.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      input_error(e.what());
    } catch (const OutputPathError& e) {
      input_error(e.what());
    } catch (const ConfigError& e) {  // ParameterError too
      config_error(e.what());
    }
  });
}

}  // namespace bioloc::python
