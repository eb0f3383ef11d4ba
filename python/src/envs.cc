// RodEnv and MdpEnv for Python: kicker._kicker.RodEnv and .MdpEnv. The GIL
// is released while the C++ side steps, resets and renders.
#include "envs.h"

#include <cmath>
#include <cstring>

#include <pybind11/stl.h>

#include "bindings.h"
#include "kicker/env/mdp/mdp_module.h"
#include "kicker/env/mdp/mdp_state.h"
#include "kicker/env/opponents/registry.h"
#include "numpy_util.h"

namespace kicker::python {

namespace {

py::array_t<double> vec3(const Vec3& v) {
  py::array_t<double> a(3);
  double* p = a.mutable_data();
  p[0] = v.x;
  p[1] = v.y;
  p[2] = v.z;
  return a;
}

std::optional<Vec3> to_vec3(const std::optional<std::vector<double>>& v, const char* name) {
  if (!v) return std::nullopt;
  if (v->size() != 3)
    throw std::invalid_argument(std::string("RodEnv.reset: options['") + name + "'] has " +
                                std::to_string(v->size()) + " values, expected 3 (x, y, z)");
  for (double x : *v)
    if (!std::isfinite(x)) throw std::invalid_argument(std::string("RodEnv.reset: options['") + name + "'] is not finite");
  return Vec3{(*v)[0], (*v)[1], (*v)[2]};
}

py::tuple rod_step_tuple(StepResult&& r) {
  return py::make_tuple(adopt(std::move(r.observation)), r.reward, r.terminated, r.truncated, rod_info(r.info));
}

py::tuple mdp_step_tuple(MdpStepResult&& r, int num_actions) {
  return py::make_tuple(r.observation, r.reward, r.terminated, r.truncated, mdp_info(std::move(r.info), num_actions));
}

py::array_t<double> box_bound(const std::vector<double>& v) { return adopt(std::vector<double>(v)); }

}  // namespace

py::dict rod_info(const StepInfo& i) {
  py::dict d;
  d["sim_time"] = i.sim_time;
  d["cycle"] = i.cycle;
  d["goal"] = goal_event_name(i.goal);
  d["ball_seen"] = i.ball_seen;
  d["truncation"] = truncation_name(i.truncation);
  d["ball_position"] = vec3(i.true_ball.position);
  d["ball_velocity"] = vec3(i.true_ball.velocity);
  return d;
}

py::array_t<std::int8_t> mask_array(const ActionMask& mask, int num_actions) {
  py::array_t<std::int8_t> a(num_actions);
  std::int8_t* p = a.mutable_data();
  for (int k = 0; k < num_actions; ++k) p[k] = mask.test(MdpAction{k}) ? 1 : 0;
  return a;
}

py::dict mdp_info(MdpInfo&& i, int num_actions) {
  py::dict d;
  d["action_mask"] = mask_array(i.action_mask, num_actions);
  py::list transitions;
  for (const Transition& t : i.transitions) transitions.append(py::cast(t));
  d["transitions"] = transitions;
  d["module"] = module_name(i.module);
  d["sim_seconds"] = i.sim_seconds;
  d["kicks"] = i.kicks;
  d["goals_for"] = i.goals_for;
  d["goals_against"] = i.goals_against;
  d["goals_overruled"] = i.goals_overruled;
  d["dead_seconds"] = i.dead_seconds;
  d["possession_lost"] = i.possession_lost;
  d["possession_won"] = i.possession_won;
  d["longest_possession"] = i.longest_possession;
  return d;
}

py::array_t<std::uint8_t> image_array(Image&& image) {
  py::ssize_t h = image.height, w = image.width;
  return adopt(std::move(image.rgb), {h, w, 3});
}

PyRodEnv::PyRodEnv(const std::string& config, const std::string& opponent, const std::string& configs_dir,
                   std::uint64_t opponent_seed)
    : env(RodEnvConfig::load(config)) {
  if (!opponent.empty()) env.set_opponent(make_opponent(opponent, configs_dir, opponent_seed));
}

PyMdpEnv::PyMdpEnv(const std::string& config, std::string camera_, int width_, int height_)
    : env(MdpEnvConfig::load(config)), camera(std::move(camera_)), width(width_), height(height_) {}

Image PyMdpEnv::render() {
  if (!renderer) renderer = std::make_unique<Renderer>(env.sim().model(), width, height);
  return renderer->render(env.sim().data(), camera);
}

void bind_envs(py::module_& m) {
  py::class_<Transition>(m, "Transition", "one module transition the Player emitted (env/mdp/transition.h)")
      .def_property_readonly("module", [](const Transition& t) { return module_name(t.module); })
      .def_property_readonly("state", [](const Transition& t) { return t.state.id; })
      .def_property_readonly("action", [](const Transition& t) { return t.action.id; })
      .def_property_readonly("next", [](const Transition& t) { return t.next.id; })
      .def_readonly("duration", &Transition::duration)
      .def_readonly("kicks", &Transition::kicks)
      .def_readonly("credited", &Transition::credited)
      .def("__repr__", [](const Transition& t) {
        return "Transition(" + std::string(module_name(t.module)) + ", " + std::string(state_name(t.state)) + " -> " +
               std::string(state_name(t.next)) + ")";
      });

  py::class_<PyRodEnv>(m, "RodEnv", "env/gym/rod_env.h: the four rods at 50 Hz")
      .def(py::init<const std::string&, const std::string&, const std::string&, std::uint64_t>(), py::arg("config"),
           py::arg("opponent") = "", py::arg("configs_dir") = "", py::arg("opponent_seed") = 0,
           py::call_guard<py::gil_scoped_release>())
      .def(
          "reset",
          [](PyRodEnv& e, std::uint64_t seed, std::optional<std::vector<double>> ball_position,
             std::optional<std::vector<double>> ball_velocity) {
            ResetOptions o;
            o.ball_position = to_vec3(ball_position, "ball_position");
            o.ball_velocity = to_vec3(ball_velocity, "ball_velocity");
            ResetResult r;
            {
              py::gil_scoped_release release;
              r = e.env.reset(seed, o);
            }
            return py::make_tuple(adopt(std::move(r.observation)), rod_info(r.info));
          },
          py::arg("seed"), py::arg("ball_position") = py::none(), py::arg("ball_velocity") = py::none())
      .def(
          "step",
          [](PyRodEnv& e, const py::array_t<double, py::array::c_style | py::array::forcecast>& action) {
            if (action.ndim() != 1)
              throw std::invalid_argument("RodEnv.step: action has " + std::to_string(action.ndim()) +
                                          " dimensions, expected shape (" +
                                          std::to_string(e.env.action_space().low.size()) + ",)");
            std::vector<double> a = to_vector(action);
            StepResult r;
            {
              py::gil_scoped_release release;
              r = e.env.step(a);
            }
            return rod_step_tuple(std::move(r));
          },
          py::arg("action"))
      .def("render",
           [](PyRodEnv& e) {
             Image img;
             {
               py::gil_scoped_release release;
               img = e.env.render();
             }
             return image_array(std::move(img));
           })
      .def_property_readonly("observation_low", [](PyRodEnv& e) { return box_bound(e.env.observation_space().low); })
      .def_property_readonly("observation_high", [](PyRodEnv& e) { return box_bound(e.env.observation_space().high); })
      .def_property_readonly("action_low", [](PyRodEnv& e) { return box_bound(e.env.action_space().low); })
      .def_property_readonly("action_high", [](PyRodEnv& e) { return box_bound(e.env.action_space().high); })
      .def_property_readonly("control_period", [](PyRodEnv& e) { return e.env.config().sim.control_period; })
      .def_property_readonly("render_shape", [](PyRodEnv& e) {
        return py::make_tuple(e.env.config().render.height, e.env.config().render.width, 3);
      });

  py::class_<PyMdpEnv>(m, "MdpEnv", "env/gym/mdp_env.h: the MDP of thesis chapter 5, one decision a step")
      .def(py::init<const std::string&, std::string, int, int>(), py::arg("config"), py::arg("camera"),
           py::arg("width"), py::arg("height"), py::call_guard<py::gil_scoped_release>())
      .def(
          "reset",
          [](PyMdpEnv& e, std::uint64_t seed) {
            std::pair<int, MdpInfo> r;
            {
              py::gil_scoped_release release;
              r = e.env.reset(seed);
            }
            return py::make_tuple(r.first, mdp_info(std::move(r.second), e.env.model().num_actions()));
          },
          py::arg("seed"))
      .def(
          "step",
          [](PyMdpEnv& e, int action) {
            MdpStepResult r;
            {
              py::gil_scoped_release release;
              r = e.env.step(action);
            }
            return mdp_step_tuple(std::move(r), e.env.model().num_actions());
          },
          py::arg("action"))
      .def("render",
           [](PyMdpEnv& e) {
             Image img;
             {
               py::gil_scoped_release release;
               img = e.render();
             }
             return image_array(std::move(img));
           })
      .def_property_readonly("num_states", [](PyMdpEnv&) { return kNumMdpStates; })
      .def_property_readonly("num_actions", [](PyMdpEnv& e) { return e.env.model().num_actions(); })
      .def("state_name", [](PyMdpEnv& e, int id) { return std::string(e.env.state_name(id)); })
      .def("action_name", [](PyMdpEnv& e, int id) { return std::string(e.env.action_name(id)); })
      .def_property_readonly("dribble", [](PyMdpEnv& e) { return dribble_form_name(e.env.config().dribble); })
      .def_property_readonly("opponent", [](PyMdpEnv& e) { return e.env.config().opponent; })
      .def_property_readonly("control_period", [](PyMdpEnv& e) { return e.env.config().sim.control_period; })
      .def_property_readonly("render_shape", [](PyMdpEnv& e) { return py::make_tuple(e.height, e.width, 3); });
}

}  // namespace kicker::python
