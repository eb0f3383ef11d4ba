// The C++ side of benchmarks/bench_python_step.py: the same loop as the
// benchmark's Python loop (reset with seed + episode, step until the episode
// ends, again), run in C++ on the same env, timed with a steady clock. The
// ratio of the two is the Python step's overhead. Each loop returns its
// wall-clock and its thread's CPU seconds (the CPU time does not count the
// time other processes of a loaded machine take the core away).
#include <time.h>

#include <chrono>

#include <pybind11/stl.h>

#include "bindings.h"
#include "envs.h"

namespace kicker::python {

namespace {

// wall-clock and CPU time of the calling thread since construction
struct Timer {
  static double cpu_now() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  }
  std::chrono::steady_clock::time_point wall0 = std::chrono::steady_clock::now();
  double cpu0 = cpu_now();
  std::pair<double, double> elapsed() const {
    return {std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count(), cpu_now() - cpu0};
  }
};

// `steps` RodEnv steps with a constant action (the benchmark's): (wall, cpu) seconds
std::pair<double, double> rod_steps(PyRodEnv& e, const std::vector<double>& action, int steps, std::uint64_t seed) {
  py::gil_scoped_release release;
  Timer timer;
  std::uint64_t episode = 0;
  e.env.reset(seed);
  for (int k = 0; k < steps; ++k) {
    StepResult r = e.env.step(action);
    if (r.terminated || r.truncated) e.env.reset(seed + ++episode);
  }
  return timer.elapsed();
}

// `steps` MdpEnv steps, each the lowest action id the mask allows
std::pair<double, double> mdp_steps(PyMdpEnv& e, int steps, std::uint64_t seed) {
  py::gil_scoped_release release;
  Timer timer;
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
  return timer.elapsed();
}

}  // namespace

void bind_bench(py::module_& m) {
  m.def("bench_rod_steps", &rod_steps, py::arg("env"), py::arg("action"), py::arg("steps"), py::arg("seed"),
        "(wall, cpu) seconds for `steps` RodEnv steps in a C++ loop (benchmarks/bench_python_step.py)");
  m.def("bench_mdp_steps", &mdp_steps, py::arg("env"), py::arg("steps"), py::arg("seed"),
        "(wall, cpu) seconds for `steps` MdpEnv steps in a C++ loop (benchmarks/bench_python_step.py)");
}

}  // namespace kicker::python
