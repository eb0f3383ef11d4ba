#include "kicker/env/sim/free_axes.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>

#include "kicker/env/world/config_error.h"

namespace kicker {

namespace {

struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

// the axis's bias force (gravity and velocity products) at angle q and
// velocity v, every other joint at its reference position and at rest.
// qfrc_bias depends on qpos and qvel alone, so those are set instead of
// resetting the whole mjData (mj_resetData zeroes its arena: 3.5 M
// instructions, 98 times per table)
double bias_at(const mjModel* m, mjData* d, int qpos, int dof, double q, double v) {
  std::copy_n(m->qpos0, m->nq, d->qpos);
  std::fill_n(d->qvel, m->nv, 0.0);
  d->qpos[qpos] = q;
  d->qvel[dof] = v;
  mj_forward(m, d);
  return d->qfrc_bias[dof];
}

}  // namespace

FreeAxes::FreeAxes(const mjModel* m, std::span<const int> joints, const std::string& file) {
  if (joints.size() > 32) throw ConfigError(file + ": FreeAxes takes at most 32 axes (a bit each)");
  std::unique_ptr<mjData, DataDeleter> scratch(mj_makeData(m));
  mjData* d = scratch.get();
  // the mass matrix at two poses: every hinge at 0, and at a quarter turn
  const std::size_t nv = static_cast<std::size_t>(m->nv);
  std::vector<mjtNum> full[2];
  for (int pose = 0; pose < 2; ++pose) {
    mj_resetData(m, d);
    if (pose == 1)
      for (int k = 0; k < m->njnt; ++k)
        if (m->jnt_type[k] == mjJNT_HINGE) d->qpos[m->jnt_qposadr[k]] = 0.5 * std::numbers::pi;
    mj_forward(m, d);
    full[pose].resize(nv * nv);
    mj_fullM(m, full[pose].data(), d->qM);
  }
  for (int j : joints) {
    const std::string name = mj_id2name(m, mjOBJ_JOINT, j) ? mj_id2name(m, mjOBJ_JOINT, j) : std::to_string(j);
    auto refuse = [&](const std::string& why) {
      throw ConfigError(file + ": joint '" + name + "' cannot be stepped as a free axis: " + why);
    };
    const int type = m->jnt_type[j];
    if (type != mjJNT_SLIDE && type != mjJNT_HINGE) refuse("neither a slide nor a hinge");
    Axis a;
    a.hinge = type == mjJNT_HINGE;
    a.qpos = m->jnt_qposadr[j];
    a.dof = m->jnt_dofadr[j];
    a.act = -1;
    for (int u = 0; u < m->nu; ++u)
      if (m->actuator_trntype[u] == mjTRN_JOINT && m->actuator_trnid[2 * u] == j) {
        if (a.act >= 0) refuse("more than one actuator");
        a.act = u;
      }
    if (a.act < 0) refuse("no actuator");
    const int u = a.act;
    if (m->actuator_dyntype[u] != mjDYN_NONE || m->actuator_gaintype[u] != mjGAIN_FIXED ||
        (m->actuator_biastype[u] != mjBIAS_NONE && m->actuator_biastype[u] != mjBIAS_AFFINE))
      refuse("its actuator is not a fixed-gain, affine-bias actuator without dynamics");
    if (m->jnt_stiffness[j] != 0 || m->dof_frictionloss[a.dof] != 0) refuse("a spring or friction loss");
    a.damping = m->dof_damping[a.dof];
    a.gear = m->actuator_gear[6 * u];  // 6 numbers per actuator; a joint uses the first
    a.gain = m->actuator_gainprm[mjNGAIN * u];
    if (m->actuator_biastype[u] == mjBIAS_AFFINE)
      for (int k = 0; k < 3; ++k) a.bias[k] = m->actuator_biasprm[mjNBIAS * u + k];
    a.ctrl_limited = m->actuator_ctrllimited[u];
    a.ctrl_lo = m->actuator_ctrlrange[2 * u];
    a.ctrl_hi = m->actuator_ctrlrange[2 * u + 1];
    a.force_limited = m->actuator_forcelimited[u];
    a.force_lo = m->actuator_forcerange[2 * u];
    a.force_hi = m->actuator_forcerange[2 * u + 1];
    a.limited = m->jnt_limited[j];
    a.lo = m->jnt_range[2 * j] + m->jnt_margin[j];
    a.hi = m->jnt_range[2 * j + 1] - m->jnt_margin[j];

    // the axis's row of the mass matrix has its diagonal only, the same at
    // both poses
    double inertia[2] = {0, 0};
    const std::size_t row = static_cast<std::size_t>(a.dof) * nv;
    for (int pose = 0; pose < 2; ++pose) {
      inertia[pose] = full[pose][row + static_cast<std::size_t>(a.dof)];
      for (std::size_t c = 0; c < nv; ++c)
        if (c != static_cast<std::size_t>(a.dof) && std::abs(full[pose][row + c]) > 1e-12 * inertia[pose])
          refuse("its mass is coupled to another degree of freedom");
    }
    if (!(inertia[0] > 0) || std::abs(inertia[1] - inertia[0]) > 1e-12 * inertia[0])
      refuse("its inertia changes with the pose");
    a.inertia = inertia[0];

    // the bias: the weight's torque, c cos q + s sin q on a hinge, constant
    // on a slide; nothing that depends on velocity
    const double q1 = type == mjJNT_HINGE ? 0.5 * std::numbers::pi : 0.01;
    const double b0 = bias_at(m, d, a.qpos, a.dof, 0.0, 0.0), b1 = bias_at(m, d, a.qpos, a.dof, q1, 0.0);
    a.weight_cos = b0;
    a.weight_sin = type == mjJNT_HINGE ? b1 : 0.0;
    const double scale = 1e-9 * (1.0 + std::abs(b0) + std::abs(b1));
    if (type == mjJNT_SLIDE && std::abs(b1 - b0) > scale) refuse("its bias force changes with its position");
    for (double q : {1.0, -2.5}) {
      const double model = type == mjJNT_HINGE ? a.weight_cos * std::cos(q) + a.weight_sin * std::sin(q) : b0;
      const double qq = type == mjJNT_HINGE ? q : 0.01 * q;
      if (std::abs(bias_at(m, d, a.qpos, a.dof, qq, 0.0) - model) > scale ||
          std::abs(bias_at(m, d, a.qpos, a.dof, qq, 7.0) - model) > scale)
        refuse("its bias force is not its weight's alone");
    }
    axes_.push_back(a);
  }
}

bool FreeAxes::clear_of_limits(const mjData* d, std::uint32_t axes) const {
  for (std::size_t i = 0; i < axes_.size(); ++i) {
    const Axis& a = axes_[i];
    if (!a.limited || !((axes >> i) & 1u)) continue;
    const double q = d->qpos[a.qpos];
    if (!(q > a.lo && q < a.hi)) return false;
  }
  return true;
}

std::uint32_t FreeAxes::at_limits(const mjData* d) const {
  std::uint32_t out = 0;
  for (std::size_t i = 0; i < axes_.size(); ++i) {
    const Axis& a = axes_[i];
    const double q = d->qpos[a.qpos];
    if (a.limited && !(q > a.lo && q < a.hi)) out |= 1u << i;
  }
  return out;
}

void FreeAxes::step(mjData* d, double dt, std::uint32_t axes) const {
  for (std::size_t i = 0; i < axes_.size(); ++i) {
    if (!((axes >> i) & 1u)) continue;
    const Axis& a = axes_[i];
    const double q = d->qpos[a.qpos], v = d->qvel[a.dof];
    // mj_fwdActuation: force = gain ctrl + b0 + b1 length + b2 velocity
    double ctrl = d->ctrl[a.act];
    if (a.ctrl_limited) ctrl = std::clamp(ctrl, a.ctrl_lo, a.ctrl_hi);
    double force = a.gain * ctrl + a.bias[0] + a.bias[1] * a.gear * q + a.bias[2] * a.gear * v;
    if (a.force_limited) force = std::clamp(force, a.force_lo, a.force_hi);
    const double bias = a.hinge ? a.weight_cos * std::cos(q) + a.weight_sin * std::sin(q) : a.weight_cos;
    const double f = a.gear * force - a.damping * v - bias;
    // the solver's (unconstrained) acceleration, then mj_Euler's with the
    // damping implicit: (M + dt B) qacc = f
    const double acc = f / a.inertia;
    d->qacc[a.dof] = acc;
    d->qacc_warmstart[a.dof] = acc;
    const double v1 = v + dt * (f / (a.inertia + dt * a.damping));
    d->qvel[a.dof] = v1;
    d->qpos[a.qpos] = q + dt * v1;
  }
}

}  // namespace kicker
