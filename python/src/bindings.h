// The parts of the Python module kicker._kicker, one function per file:
// envs.cc (RodEnv, MdpEnv), vector.cc (the vector envs), adp.cc (the ADP
// agent and its tables). module.cc calls them.
#pragma once

#include <pybind11/pybind11.h>

namespace kicker::python {

void bind_envs(pybind11::module_& m);
void bind_vector(pybind11::module_& m);
void bind_adp(pybind11::module_& m);

}  // namespace kicker::python
