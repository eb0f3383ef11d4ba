// The parts of the Python module kicker._kicker, one function per file:
// envs.cc (RodEnv, MdpEnv), vector.cc (the vector envs), adp.cc (the ADP
// agent and its tables), bench.cc, video.cc. module.cc calls them.
#pragma once

#include <pybind11/pybind11.h>

namespace kicker::python {

void bind_envs(pybind11::module_& m);
void bind_vector(pybind11::module_& m);
void bind_adp(pybind11::module_& m);
void bind_bench(pybind11::module_& m);  // bench.cc: the C++ loops of the step benchmark
void bind_video(pybind11::module_& m);  // video.cc: frames to a video file

}  // namespace kicker::python
