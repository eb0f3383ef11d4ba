// kicker._kicker: the C++ environments and the ADP agent for Python. The
// pure-Python package kicker/ wraps it with Gymnasium's API; users import
// kicker, not this module. C++ errors become Python exceptions carrying the
// C++ message: ConfigError → kicker.ConfigError (a ValueError),
// std::invalid_argument → ValueError, std::out_of_range → IndexError,
// std::logic_error → RuntimeError.
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "kicker/env/world/config_error.h"

PYBIND11_MODULE(_kicker, m) {
  namespace py = pybind11;
  m.doc() = "Kicker's C++ environments and ADP agent (use the kicker package)";
  static py::exception<kicker::ConfigError> config_error(m, "ConfigError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const kicker::ConfigError& e) {
      config_error(e.what());
    } catch (const std::logic_error& e) {
      // invalid_argument, out_of_range, domain_error and length_error are
      // logic_errors that pybind11 maps itself: only the rest is ours
      if (dynamic_cast<const std::invalid_argument*>(&e) || dynamic_cast<const std::out_of_range*>(&e) ||
          dynamic_cast<const std::domain_error*>(&e) || dynamic_cast<const std::length_error*>(&e))
        throw;
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });
  kicker::python::bind_envs(m);
  kicker::python::bind_vector(m);
  kicker::python::bind_adp(m);
  kicker::python::bind_bench(m);
  kicker::python::bind_video(m);
}
