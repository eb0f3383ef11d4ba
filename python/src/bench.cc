// The C++ side of benchmarks/bench_python_step.py: the same loop as the
// benchmark's Python loop (reset with seed + episode, step until the episode
// ends, again), run in C++ on the same env, timed with a steady clock. The
// ratio of the two is the Python step's overhead.
#include <chrono>

#include <pybind11/stl.h>

#include "bindings.h"
#include "envs.h"

namespace kicker::python {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// `steps` RodEnv steps with a constant action (the benchmark's), wall-clock seconds
double rod_steps(PyRodEnv& e, const std::vector<double>& action, int steps, std::uint64_t seed) {
  py::gil_scoped_release release;
  auto t0 = std::chrono::steady_clock::now();
  std::uint64_t episode = 0;
  e.env.reset(seed);
  for (int k = 0; k < steps; ++k) {
    StepResult r = e.env.step(action);
    if (r.terminated || r.truncated) e.env.reset(seed + ++episode);
  }
  return seconds_since(t0);
}

// `steps` MdpEnv steps, each the lowest action id the mask allows
double mdp_steps(PyMdpEnv& e, int steps, std::uint64_t seed) {
  py::gil_scoped_release release;
  auto t0 = std::chrono::steady_clock::now();
  std::uint64_t episode = 0;
  const int n = e.env.model().num_actions();
  auto first_allowed = [n](const ActionMask& m) {
    for (int a = 0; a < n; ++a)
      if (m.test(MdpAction{a})) return a;
    return 0;
  };
  auto [state, info] = e.env.reset(seed);
  int action = first_allowed(info.action_mask);
  for (int k = 0; k < steps; ++k) {
    MdpStepResult r = e.env.step(action);
    if (r.terminated || r.truncated) {
      auto [s, i] = e.env.reset(seed + ++episode);
      action = first_allowed(i.action_mask);
    } else {
      action = first_allowed(r.info.action_mask);
    }
  }
  return seconds_since(t0);
}

}  // namespace

void bind_bench(py::module_& m) {
  m.def("bench_rod_steps", &rod_steps, py::arg("env"), py::arg("action"), py::arg("steps"), py::arg("seed"),
        "seconds for `steps` RodEnv steps in a C++ loop (benchmarks/bench_python_step.py)");
  m.def("bench_mdp_steps", &mdp_steps, py::arg("env"), py::arg("steps"), py::arg("seed"),
        "seconds for `steps` MdpEnv steps in a C++ loop (benchmarks/bench_python_step.py)");
}

}  // namespace kicker::python
