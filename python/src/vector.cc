// The vector envs for Python: kicker._kicker.RodVectorEnv and
// .MdpVectorEnv, N envs on env/gym's thread pool (VectorEnv: env i seeded
// from derive_seed(seed, i), next-step autoreset). Results come back as
// batched numpy arrays; the GIL is released while the pool steps.
#include <cstring>

#include <pybind11/stl.h>

#include "bindings.h"
#include "envs.h"
#include "kicker/env/opponents/registry.h"
#include "numpy_util.h"

namespace kicker::python {

namespace {

// RodEnv in the shape VectorEnv pools (reset(seed) → (obs, info))
struct PooledRodEnv {
  explicit PooledRodEnv(RodEnv&& e) : env(std::move(e)) {}
  std::pair<std::vector<double>, StepInfo> reset(std::uint64_t seed) {
    ResetResult r = env.reset(seed);
    return {std::move(r.observation), r.info};
  }
  StepResult step(const std::vector<double>& action) { return env.step(action); }
  RodEnv env;
};
using RodVector = VectorEnv<PooledRodEnv, std::vector<double>, StepInfo, StepResult, std::vector<double>>;

class PyRodVectorEnv {
 public:
  PyRodVectorEnv(const std::string& config, int n, int threads, const std::string& opponent,
                 const std::string& configs_dir)
      : config_(RodEnvConfig::load(config)),
        vec_(n, threads, [&](int i) {
          auto e = std::make_unique<PooledRodEnv>(RodEnv(config_));
          if (!opponent.empty())
            e->env.set_opponent(make_opponent(opponent, configs_dir, static_cast<std::uint64_t>(i)));
          return e;
        }) {
    obs_dim_ = static_cast<py::ssize_t>(vec_.env(0).env.observation_space().low.size());
    act_dim_ = static_cast<py::ssize_t>(vec_.env(0).env.action_space().low.size());
  }

  py::tuple reset(std::uint64_t seed) {
    std::vector<std::pair<std::vector<double>, StepInfo>> r;
    {
      py::gil_scoped_release release;
      r = vec_.reset(seed);
    }
    const py::ssize_t n = vec_.size();
    py::array_t<double> obs({n, obs_dim_});
    std::vector<const StepInfo*> infos;
    for (py::ssize_t i = 0; i < n; ++i) {
      std::memcpy(obs.mutable_data(i, 0), r[i].first.data(), sizeof(double) * r[i].first.size());
      infos.push_back(&r[i].second);
    }
    return py::make_tuple(obs, batch_infos(infos, nullptr));
  }

  py::tuple step(const py::array_t<double, py::array::c_style | py::array::forcecast>& actions) {
    const py::ssize_t n = vec_.size();
    if (actions.ndim() != 2 || actions.shape(0) != n || actions.shape(1) != act_dim_)
      throw std::invalid_argument("RodVectorEnv.step: actions must have shape (" + std::to_string(n) + ", " +
                                  std::to_string(act_dim_) + ")");
    std::vector<std::vector<double>> a(static_cast<std::size_t>(n));
    for (py::ssize_t i = 0; i < n; ++i) a[i].assign(actions.data(i, 0), actions.data(i, 0) + act_dim_);
    const std::vector<RodVector::StepResult>* r = nullptr;
    {
      py::gil_scoped_release release;
      r = &vec_.step(a);
    }
    py::array_t<double> obs({n, obs_dim_}), reward(n);
    py::array_t<bool> terminated(n), truncated(n), autoreset(n);
    std::vector<const StepInfo*> infos;
    for (py::ssize_t i = 0; i < n; ++i) {
      const auto& s = (*r)[i];
      std::memcpy(obs.mutable_data(i, 0), s.result.observation.data(), sizeof(double) * s.result.observation.size());
      reward.mutable_at(i) = s.result.reward;
      terminated.mutable_at(i) = s.result.terminated;
      truncated.mutable_at(i) = s.result.truncated;
      autoreset.mutable_at(i) = s.autoreset;
      infos.push_back(&s.result.info);
    }
    return py::make_tuple(obs, reward, terminated, truncated, batch_infos(infos, &autoreset));
  }

  int size() const { return vec_.size(); }

 private:
  static py::dict batch_infos(const std::vector<const StepInfo*>& infos, const py::array_t<bool>* autoreset) {
    const auto n = static_cast<py::ssize_t>(infos.size());
    py::array_t<double> sim_time(n), ball({n, py::ssize_t{3}});
    py::array_t<std::int64_t> cycle(n);
    py::array_t<bool> seen(n);
    py::list goal, truncation;
    for (py::ssize_t i = 0; i < n; ++i) {
      const StepInfo& s = *infos[i];
      sim_time.mutable_at(i) = s.sim_time;
      cycle.mutable_at(i) = s.cycle;
      seen.mutable_at(i) = s.ball_seen;
      ball.mutable_at(i, 0) = s.true_ball.position.x;
      ball.mutable_at(i, 1) = s.true_ball.position.y;
      ball.mutable_at(i, 2) = s.true_ball.position.z;
      goal.append(goal_event_name(s.goal));
      truncation.append(truncation_name(s.truncation));
    }
    py::dict d;
    d["sim_time"] = sim_time;
    d["cycle"] = cycle;
    d["ball_seen"] = seen;
    d["ball_position"] = ball;
    d["goal"] = goal;
    d["truncation"] = truncation;
    if (autoreset) d["autoreset"] = *autoreset;
    return d;
  }

  RodEnvConfig config_;
  RodVector vec_;
  py::ssize_t obs_dim_ = 0, act_dim_ = 0;
};

class PyMdpVectorEnv {
 public:
  PyMdpVectorEnv(const std::string& config, int n, int threads)
      : config_(MdpEnvConfig::load(config)),
        vec_(n, threads, [&](int) { return std::make_unique<MdpEnv>(config_); }),
        num_actions_(vec_.env(0).model().num_actions()) {}

  py::tuple reset(std::uint64_t seed) {
    std::vector<std::pair<int, MdpInfo>> r;
    {
      py::gil_scoped_release release;
      r = vec_.reset(seed);
    }
    const py::ssize_t n = vec_.size();
    py::array_t<std::int64_t> obs(n);
    std::vector<const MdpInfo*> infos;
    for (py::ssize_t i = 0; i < n; ++i) {
      obs.mutable_at(i) = r[i].first;
      infos.push_back(&r[i].second);
    }
    return py::make_tuple(obs, batch_infos(infos, nullptr));
  }

  py::tuple step(const py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>& actions) {
    const py::ssize_t n = vec_.size();
    if (actions.ndim() != 1 || actions.shape(0) != n)
      throw std::invalid_argument("MdpVectorEnv.step: actions must have shape (" + std::to_string(n) + ",)");
    std::vector<int> a(static_cast<std::size_t>(n));
    for (py::ssize_t i = 0; i < n; ++i) {
      std::int64_t x = actions.at(i);
      if (x < 0 || x >= num_actions_)
        throw std::invalid_argument("MdpVectorEnv.step: actions[" + std::to_string(i) + "] = " + std::to_string(x) +
                                    " is out of range [0, " + std::to_string(num_actions_) + ")");
      a[i] = static_cast<int>(x);
    }
    const std::vector<MdpVectorEnv::StepResult>* r = nullptr;
    {
      py::gil_scoped_release release;
      r = &vec_.step(a);
    }
    py::array_t<std::int64_t> obs(n);
    py::array_t<double> reward(n);
    py::array_t<bool> terminated(n), truncated(n), autoreset(n);
    std::vector<const MdpInfo*> infos;
    for (py::ssize_t i = 0; i < n; ++i) {
      const auto& s = (*r)[i];
      obs.mutable_at(i) = s.result.observation;
      reward.mutable_at(i) = s.result.reward;
      terminated.mutable_at(i) = s.result.terminated;
      truncated.mutable_at(i) = s.result.truncated;
      autoreset.mutable_at(i) = s.autoreset;
      infos.push_back(&s.result.info);
    }
    return py::make_tuple(obs, reward, terminated, truncated, batch_infos(infos, &autoreset));
  }

  int size() const { return vec_.size(); }
  int num_actions() const { return num_actions_; }

 private:
  py::dict batch_infos(const std::vector<const MdpInfo*>& infos, const py::array_t<bool>* autoreset) const {
    const auto n = static_cast<py::ssize_t>(infos.size());
    py::array_t<std::int8_t> mask({n, static_cast<py::ssize_t>(num_actions_)});
    py::array_t<double> sim_seconds(n);
    py::array_t<std::int64_t> kicks(n), goals_for(n), goals_against(n);
    py::list module, transitions;
    for (py::ssize_t i = 0; i < n; ++i) {
      const MdpInfo& s = *infos[i];
      for (int k = 0; k < num_actions_; ++k) mask.mutable_at(i, k) = s.action_mask.test(MdpAction{k}) ? 1 : 0;
      sim_seconds.mutable_at(i) = s.sim_seconds;
      kicks.mutable_at(i) = s.kicks;
      goals_for.mutable_at(i) = s.goals_for;
      goals_against.mutable_at(i) = s.goals_against;
      module.append(module_name(s.module));
      py::list t;
      for (const Transition& x : s.transitions) t.append(py::cast(x));
      transitions.append(t);
    }
    py::dict d;
    d["action_mask"] = mask;
    d["sim_seconds"] = sim_seconds;
    d["kicks"] = kicks;
    d["goals_for"] = goals_for;
    d["goals_against"] = goals_against;
    d["module"] = module;
    d["transitions"] = transitions;
    if (autoreset) d["autoreset"] = *autoreset;
    return d;
  }

  MdpEnvConfig config_;
  MdpVectorEnv vec_;
  int num_actions_;
};

}  // namespace

void bind_vector(py::module_& m) {
  m.def("derive_seed", &derive_seed, py::arg("seed"), py::arg("index"), py::arg("episode") = 0,
        "the seed of env `index`'s episode `episode` in a vector env reset with `seed`");
  py::class_<PyRodVectorEnv>(m, "RodVectorEnv", "N RodEnvs on a thread pool")
      .def(py::init<const std::string&, int, int, const std::string&, const std::string&>(), py::arg("config"),
           py::arg("num_envs"), py::arg("threads"), py::arg("opponent") = "", py::arg("configs_dir") = "",
           py::call_guard<py::gil_scoped_release>())
      .def("reset", &PyRodVectorEnv::reset, py::arg("seed"))
      .def("step", &PyRodVectorEnv::step, py::arg("actions"))
      .def_property_readonly("num_envs", &PyRodVectorEnv::size);
  py::class_<PyMdpVectorEnv>(m, "MdpVectorEnv", "N MdpEnvs on a thread pool")
      .def(py::init<const std::string&, int, int>(), py::arg("config"), py::arg("num_envs"), py::arg("threads"),
           py::call_guard<py::gil_scoped_release>())
      .def("reset", &PyMdpVectorEnv::reset, py::arg("seed"))
      .def("step", &PyMdpVectorEnv::step, py::arg("actions"))
      .def_property_readonly("num_envs", &PyMdpVectorEnv::size)
      .def_property_readonly("num_actions", &PyMdpVectorEnv::num_actions);
}

}  // namespace kicker::python
