// FreeAxes: the rods' equations of motion for steps in which no figure can
// touch the ball (free steps, SimTable). A rod's slide runs along its
// hinge's axis, so neither axis moves the other's mass: each is one degree
// of freedom of constant inertia, driven by its PD actuator, damped, and
// (the hinge) turned by the figures' weight. FreeAxes integrates each as
// MuJoCo 2.2.2's Euler integrator does (damping implicit, velocity first,
// then position), so that SimTable can step the ball alone meanwhile.
//
// Written by hand because MuJoCo cannot step a subset of a model's degrees
// of freedom: on the whole model the rods' sixteen axes cost half of every
// step, here a few multiplications each. Every constant is read off the
// model (the mass matrix's diagonal, the weight's torque at two angles, the
// actuators' gain and bias), and the constructor refuses a model in which
// the axes are not independent (an off-diagonal mass term, a velocity-
// dependent bias, springs or friction loss). tests/sim/free_axes_test.cc
// holds it to mj_step.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

struct mjModel_;
struct mjData_;

namespace kicker {

class FreeAxes {
 public:
  // the axes of `joints` (slide or hinge joints, each with one actuator of
  // its own among the model's); throws ConfigError naming `file` when the
  // model's axes are not independent as described above
  FreeAxes(const mjModel_* m, std::span<const int> joints, const std::string& file);

  // the axes a call concerns: bit i, the constructor's joints[i]
  static constexpr std::uint32_t kEveryAxis = ~0u;
  // true when no axis of `axes` is at a joint limit (a limit is a
  // constraint: such a step is the whole model's)
  bool clear_of_limits(const mjData_* d, std::uint32_t axes = kEveryAxis) const;
  // the axes at a joint limit (bit i: joints[i])
  std::uint32_t at_limits(const mjData_* d) const;
  // one step of dt on every axis of `axes`: qpos, qvel, qacc and
  // qacc_warmstart as mj_step would leave them (d->ctrl holds this step's
  // commands)
  void step(mjData_* d, double dt, std::uint32_t axes = kEveryAxis) const;

 private:
  struct Axis {
    bool hinge = false;
    int qpos = 0, dof = 0, act = 0;
    double inertia = 0, damping = 0;  // armature included; N s/m or N m s/rad
    double gear = 1, gain = 0, bias[3] = {0, 0, 0};
    bool ctrl_limited = false, force_limited = false;
    double ctrl_lo = 0, ctrl_hi = 0, force_lo = 0, force_hi = 0;
    bool limited = false;
    double lo = 0, hi = 0;           // joint range
    double weight_cos = 0, weight_sin = 0;  // bias force: weight_cos cos q + weight_sin sin q (a slide's: weight_cos)
  };
  std::vector<Axis> axes_;
};

}  // namespace kicker
