// The single environments as the Python module holds them: RodEnv with its
// opponent, MdpEnv with a renderer, and their results as Python objects
// (observations and images as numpy arrays over the C++ memory).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "kicker/env/gym/mdp_env.h"
#include "kicker/env/gym/rod_env.h"
#include "kicker/env/sim/renderer.h"

namespace kicker::python {

namespace py = pybind11;

// info of a RodEnv step, as a dict
py::dict rod_info(const StepInfo& i);
// info of an MdpEnv step: action_mask (int8, one per action), transitions
// (kicker.Transition), module and the counts since reset
py::dict mdp_info(MdpInfo&& i, int num_actions);
// the mask as Gymnasium's masked-action convention has it: int8, 1 = allowed
py::array_t<std::int8_t> mask_array(const ActionMask& mask, int num_actions);
py::array_t<std::uint8_t> image_array(Image&& image);

// RodEnv with a named opponent from env/opponents' registry ("" = the
// default: the opponent's rods held still and centred)
struct PyRodEnv {
  PyRodEnv(const std::string& config, const std::string& opponent, const std::string& configs_dir,
           std::uint64_t opponent_seed);
  RodEnv env;
};

// MdpEnv and, on first render(), an off-screen renderer of its table
struct PyMdpEnv {
  PyMdpEnv(const std::string& config, std::string camera, int width, int height);
  Image render();
  MdpEnv env;
  std::string camera;
  int width, height;
  std::unique_ptr<Renderer> renderer;
};

}  // namespace kicker::python
