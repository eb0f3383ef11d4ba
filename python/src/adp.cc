// The ADP agent and its tables for Python: kicker._kicker.AdpAgent. A new
// agent for an MdpEnv, or one loaded from a table file; it chooses for an
// MdpEnv stepped from Python (choose + observe), or trains and evaluates on
// one in C++ (agents/training's play_game) with the GIL released.
#include <memory>
#include <optional>

#include <pybind11/stl.h>

#include "bindings.h"
#include "envs.h"
#include "kicker/agents/adp/fixed_policy.h"
#include "kicker/agents/adp/table_file.h"
#include "kicker/agents/training/evaluator.h"
#include "kicker/agents/training/trainer.h"
#include "kicker/env/mdp/mdp_module.h"

namespace kicker::python {

namespace {

// an AdpAgent with the model of its dribble form and the transient rules a
// saved table records
class PyAdpAgent {
 public:
  // a new agent for env (its dribble form and rewards), configured by adp_config
  PyAdpAgent(PyMdpEnv& env, const std::string& adp_config, std::uint64_t seed)
      : model_(std::make_unique<MdpModel>(env.env.config().dribble)),
        agent_(std::make_unique<AdpAgent>(*model_, AdpConfig::load(adp_config), rewards_of(env.env.config()), seed)),
        player_(env.env.config().player) {}
  // a table file's agent (the counts, config and rewards it holds)
  PyAdpAgent(const TableData& data, std::uint64_t seed)
      : model_(std::make_unique<MdpModel>(data.form)),
        agent_(std::make_unique<AdpAgent>(data.make_agent(*model_, seed))),
        player_(data.player) {}

  int choose(int state, const py::array_t<std::int8_t, py::array::c_style | py::array::forcecast>& mask) {
    const int n = model_->num_actions();
    if (state < 0 || state >= kNumMdpStates)
      throw std::invalid_argument("AdpAgent.choose: no state " + std::to_string(state));
    if (mask.ndim() != 1 || mask.shape(0) != n)
      throw std::invalid_argument("AdpAgent.choose: the mask must have shape (" + std::to_string(n) + ",)");
    std::vector<std::uint64_t> words(static_cast<std::size_t>((n + 63) / 64), 0);
    for (int k = 0; k < n; ++k)
      if (mask.at(k) != 0) words[static_cast<std::size_t>(k / 64)] |= std::uint64_t{1} << (k % 64);
    ActionMask m(words, n);
    if (!m.any()) throw std::invalid_argument("AdpAgent.choose: the mask allows no action");
    py::gil_scoped_release release;
    return agent_->choose(MdpState{state}, m).id;
  }

  void observe(const Transition& t) { agent_->observe(t); }

  // plays `games` games on env, learning; game g seeded by derive_seed(seed, g)
  PlayStats train(PyMdpEnv& env, int games, std::uint64_t seed) { return play(*agent_, env, games, seed); }
  // plays `games` games with a copy of the agent, its policy fixed (iterated
  // once, no learning): the agent itself is left as it was
  PlayStats evaluate(PyMdpEnv& env, int games, std::uint64_t seed) {
    AdpAgent fixed = *agent_;
    fix_policy(fixed);
    return play(fixed, env, games, seed);
  }

  void save(const std::string& file, const std::map<std::string, std::string>& info) const {
    save_table(file, TableData::from_agent(*agent_, player_, info), agent_.get());
  }

  AdpAgent& agent() { return *agent_; }
  const MdpModel& model() const { return *model_; }

 private:
  PlayStats play(AdpAgent& agent, PyMdpEnv& env, int games, std::uint64_t seed) {
    if (env.env.config().dribble != model_->form())
      throw std::invalid_argument(std::string("AdpAgent: the env plays the ") + dribble_form_name(env.env.config().dribble) +
                                  " dribble form, the agent's table is " + dribble_form_name(model_->form()));
    if (games < 0) throw std::invalid_argument("AdpAgent: games must not be negative");
    PlayStats stats;
    py::gil_scoped_release release;
    for (int g = 0; g < games; ++g) play_game(env.env, agent, derive_seed(seed, static_cast<std::uint64_t>(g)), -1, stats);
    return stats;
  }

  std::unique_ptr<MdpModel> model_;
  std::unique_ptr<AdpAgent> agent_;
  PlayerConfig player_;
};

py::dict stats_dict(const PlayStats& s) {
  py::dict d;
  d["games"] = s.games;
  d["goals_for"] = s.goals_for;
  d["goals_against"] = s.goals_against;
  d["truncated"] = s.truncated;
  d["goals_overruled"] = s.goals_overruled;
  d["decisions"] = s.decisions;
  d["kicks"] = s.kicks;
  d["sim_seconds"] = s.sim_seconds;
  d["dead_seconds"] = s.dead_seconds;
  d["transitions"] = s.total_transitions();
  d["goals_for_per_hour"] = s.goals_for_per_hour();
  d["goals_against_per_hour"] = s.goals_against_per_hour();
  return d;
}

}  // namespace

void bind_adp(py::module_& m) {
  py::class_<PyAdpAgent>(m, "AdpAgent", "agents/adp/adp_agent.h: the thesis's ADP agent")
      .def(py::init<PyMdpEnv&, const std::string&, std::uint64_t>(), py::arg("env"), py::arg("adp_config"),
           py::arg("seed") = 0)
      .def_static(
          "load",
          [](const std::string& file, std::uint64_t seed) {
            TableData data = load_table(file);
            return std::make_unique<PyAdpAgent>(data, seed);
          },
          py::arg("file"), py::arg("seed") = 0)
      .def("save", &PyAdpAgent::save, py::arg("file"), py::arg("info") = std::map<std::string, std::string>{})
      .def("choose", &PyAdpAgent::choose, py::arg("state"), py::arg("action_mask"))
      .def("observe", &PyAdpAgent::observe, py::arg("transition"))
      .def(
          "train", [](PyAdpAgent& a, PyMdpEnv& env, int games, std::uint64_t seed) { return stats_dict(a.train(env, games, seed)); },
          py::arg("env"), py::arg("games"), py::arg("seed") = 1)
      .def(
          "evaluate",
          [](PyAdpAgent& a, PyMdpEnv& env, int games, std::uint64_t seed) { return stats_dict(a.evaluate(env, games, seed)); },
          py::arg("env"), py::arg("games"), py::arg("seed") = 1)
      .def("iterate_offline", [](PyAdpAgent& a) {
        py::gil_scoped_release release;
        a.agent().iterate_offline();
      })
      .def("set_learning", [](PyAdpAgent& a, bool on) { a.agent().set_learning(on); }, py::arg("on"))
      .def(
          "policy",
          [](PyAdpAgent& a, int state) -> std::optional<int> {
            if (state < 0 || state >= kNumMdpStates) throw std::invalid_argument("AdpAgent.policy: no state " + std::to_string(state));
            auto p = a.agent().policy(MdpState{state});
            return p ? std::optional<int>(p->id) : std::nullopt;
          },
          py::arg("state"))
      .def(
          "utility",
          [](PyAdpAgent& a, int state) {
            if (state < 0 || state >= kNumMdpStates) throw std::invalid_argument("AdpAgent.utility: no state " + std::to_string(state));
            return a.agent().utility(MdpState{state});
          },
          py::arg("state"))
      .def_property_readonly("dribble", [](PyAdpAgent& a) { return dribble_form_name(a.model().form()); })
      .def_property_readonly("num_actions", [](PyAdpAgent& a) { return a.model().num_actions(); })
      .def_property_readonly("transitions", [](PyAdpAgent& a) {
        std::int64_t n = 0;
        for (int k = 0; k < kNumModules; ++k) n += a.agent().table().module_total(static_cast<Module>(k));
        return n;
      });
}

}  // namespace kicker::python
