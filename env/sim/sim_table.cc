#include "kicker/env/sim/sim_table.h"

#include <mujoco/mjxmacro.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>
#include <vector>
#include <string>

#include "kicker/env/sim/live_step.h"
#include "kicker/env/world/config_error.h"

namespace kicker {

namespace {

const char* team_name(Team t) { return t == Team::Robot ? "robot" : "opponent"; }

int require_id(const mjModel* m, mjtObj type, const std::string& name, const std::string& file) {
  int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw ConfigError(file + ": model has no " + std::string(mju_type2Str(type)) + " '" + name + "'");
  return id;
}

TrapezoidProfile midpoint(const TrapezoidProfile& a, const TrapezoidProfile& b) {
  return {0.5 * (a.position + b.position), 0.5 * (a.velocity + b.velocity)};
}

RodState mirrored(const RodState& r) { return {-r.slide, -r.angle, -r.slide_velocity, -r.angle_velocity}; }

}  // namespace

const char* goal_event_name(GoalEvent g) {
  switch (g) {
    case GoalEvent::None: return "none";
    case GoalEvent::RobotScored: return "robot_scored";
    case GoalEvent::OpponentScored: return "opponent_scored";
  }
  return "?";
}

namespace {
// mj_copyData without the stack. MuJoCo's stack is scratch memory that
// each call takes and gives back (pstack is 0 between steps); nothing
// reads it before writing it, so the continuation is bit for bit the same.
// Here the stack is three times the buffer (11 MB against 3.4 MB), and a
// planner restores a state for every playout.
void copy_state(mjData* dest, const mjModel* m, const mjData* src) {
  const mjData keep = *dest;
  *dest = *src;
  dest->buffer = keep.buffer;
  dest->stack = keep.stack;
#define X(type, name, nr, nc) dest->name = keep.name;
  MJDATA_POINTERS
#undef X
  std::memcpy(dest->buffer, src->buffer, static_cast<std::size_t>(m->nbuffer));
}
}  // namespace

// mjData of states saved and released, for the next save(): a new one
// allocates 14 MB, and every page of its buffer faults in when first copied
// into. Shared with the states' deleters (a state may outlive its table),
// which may run on any thread.
struct SimTable::DataPool {
  static constexpr std::size_t kKeep = 64;
  std::mutex mutex;
  std::vector<mjData*> free;
  ~DataPool() {
    for (mjData* d : free) mj_deleteData(d);
  }
};

SimTable::SimTable(const SimConfig& config)
    : config_(config), opponent_(std::make_shared<HoldCentered>()), schedule_(config_.table) {
  saved_ = std::make_shared<DataPool>();
  const std::string file = config_.model_file.string();
  char error[1024] = "";
  m_ = mj_loadXML(file.c_str(), nullptr, error, sizeof error);
  if (!m_) throw ConfigError(file + ": cannot load MJCF: " + error);
  d_ = mj_makeData(m_);
  if (std::abs(m_->opt.timestep - config_.table.physics.timestep) > 1e-12)
    throw ConfigError(file + ": timestep differs from the table config; regenerate with `kicker mjcf`");
  substeps_ = config_.substeps();
  if (m_->opt.integrator != mjINT_EULER)
    throw ConfigError(file + ": SimTable steps with the Euler integrator; regenerate with `kicker mjcf`");

  int ball_joint = require_id(m_, mjOBJ_JOINT, "ball", file);
  ball_qpos_ = m_->jnt_qposadr[ball_joint];
  ball_dof_ = m_->jnt_dofadr[ball_joint];
  goal_site_[0] = require_id(m_, mjOBJ_SITE, "goal_robot", file);
  goal_site_[1] = require_id(m_, mjOBJ_SITE, "goal_opponent", file);
  for (Team team : {Team::Robot, Team::Opponent}) {
    for (int i = 0; i < kRodsPerTeam; ++i) {
      RodRole role = static_cast<RodRole>(i);
      std::string name = std::string(team_name(team)) + "_" + rod_role_name(role);
      int k = axis_index(team, role);
      int js = require_id(m_, mjOBJ_JOINT, name + "_slide", file);
      int jh = require_id(m_, mjOBJ_JOINT, name + "_hinge", file);
      AxisIds& a = ids_[k];
      a.slide_qpos = m_->jnt_qposadr[js];
      a.slide_dof = m_->jnt_dofadr[js];
      a.hinge_qpos = m_->jnt_qposadr[jh];
      a.hinge_dof = m_->jnt_dofadr[jh];
      a.slide_act = require_id(m_, mjOBJ_ACTUATOR, name + "_slide", file);
      a.hinge_act = require_id(m_, mjOBJ_ACTUATOR, name + "_hinge", file);
      // the servo gains live in the model (gain kp, bias 0 −kp −kv)
      slide_kp_[k] = m_->actuator_gainprm[a.slide_act * mjNGAIN];
      slide_kv_[k] = -m_->actuator_biasprm[a.slide_act * mjNBIAS + 2];
      hinge_kp_[k] = m_->actuator_gainprm[a.hinge_act * mjNGAIN];
      hinge_kv_[k] = -m_->actuator_biasprm[a.hinge_act * mjNBIAS + 2];
      if (!(slide_kp_[k] > 0) || !(hinge_kp_[k] > 0))
        throw ConfigError(file + ": actuators of '" + name + "' need a positive gain");
    }
  }
  index_pairs(file);
  if (config_.table.physics.free_steps || config_.table.physics.partial_steps) {
    if (config_.table.physics.free_steps) ball_world_ = std::make_unique<BallWorld>(config_.table, m_, file);
    std::vector<int> joints;  // axis k's slide and hinge: FreeAxes's axes 2k and 2k + 1
    for (const AxisIds& a : ids_)
      for (int dof : {a.slide_dof, a.hinge_dof}) joints.push_back(m_->dof_jntid[dof]);
    free_axes_ = std::make_unique<FreeAxes>(m_, joints, file);
  }
  reset(0);
}

void SimTable::index_pairs(const std::string& file) {
  std::array<int, 2 * kRodsPerTeam> rod_body{};
  for (Team team : {Team::Robot, Team::Opponent})
    for (int i = 0; i < kRodsPerTeam; ++i) {
      const std::string name = std::string(team_name(team)) + "_" + rod_role_name(static_cast<RodRole>(i));
      rod_body[axis_index(team, static_cast<RodRole>(i))] = require_id(m_, mjOBJ_BODY, name, file);
    }
  for (int p = 0; p < m_->npair; ++p) {
    const ContactPair q = ContactPair::read(m_, p);
    int rod = -1;
    for (int k = 0; k < 2 * kRodsPerTeam; ++k)
      if (m_->geom_bodyid[q.geom1] == rod_body[k] || m_->geom_bodyid[q.geom2] == rod_body[k]) rod = k;
    (rod < 0 ? static_pairs_ : rod_pairs_[rod]).push_back(q);
  }
  // the moving geoms each group of pairs tests (the ball's among the
  // table's own), each geom once
  auto add_live = [&](std::vector<int>& out, const std::vector<ContactPair>& pairs) {
    for (const ContactPair& q : pairs)
      for (int g : {q.geom1, q.geom2})
        if (m_->geom_bodyid[g] != 0 && std::find(out.begin(), out.end(), g) == out.end() &&
            std::find(static_live_geoms_.begin(), static_live_geoms_.end(), g) == static_live_geoms_.end())
          out.push_back(g);
  };
  add_live(static_live_geoms_, static_pairs_);
  for (int k = 0; k < 2 * kRodsPerTeam; ++k) add_live(rod_live_geoms_[k], rod_pairs_[k]);
  rods_in_use_ = kNoRodsWritten;  // the first use_pairs writes every pair
  use_pairs(StepSchedule::kAllRods);
}

void SimTable::use_pairs(std::uint32_t rods) {
  if (rods == rods_in_use_) return;
  // the table's own pairs come first and stay; only the rods' follow
  int n = static_cast<int>(static_pairs_.size());
  if (rods_in_use_ == kNoRodsWritten)
    for (int p = 0; p < n; ++p) static_pairs_[static_cast<std::size_t>(p)].write(m_, p);
  live_geoms_ = static_live_geoms_;
  for (int k = 0; k < 2 * kRodsPerTeam; ++k)
    if (rods & (1u << k)) {
      for (const ContactPair& q : rod_pairs_[k]) q.write(m_, n++);
      live_geoms_.insert(live_geoms_.end(), rod_live_geoms_[k].begin(), rod_live_geoms_[k].end());
    }
  m_->npair = n;
  rods_in_use_ = rods;
}

SimTable::~SimTable() {
  mj_deleteData(d_);
  mj_deleteModel(m_);
}

void SimTable::reset(std::uint64_t seed) {
  mj_resetData(m_, d_);
  s_ = SimState{};
  s_.rng.seed(seed);
  for (RodCommand& c : s_.commands) c = RodCommand{};
  opponent_->reset(seed ^ 0x9e3779b97f4a7c15ULL);
  place_ball({0, 0, config_.table.ball.radius});
}

void SimTable::place_ball(const Vec3& p, const Vec3& v, const Vec3& w) {
  mjtNum* q = d_->qpos + ball_qpos_;
  q[0] = p.x, q[1] = p.y, q[2] = p.z;
  q[3] = 1, q[4] = 0, q[5] = 0, q[6] = 0;
  mjtNum* qd = d_->qvel + ball_dof_;
  qd[0] = v.x, qd[1] = v.y, qd[2] = v.z;
  qd[3] = w.x, qd[4] = w.y, qd[5] = w.z;
  s_.goal = GoalEvent::None;
  mj_forward(m_, d_);
  poses_complete_ = true;
  // the camera has seen the ball there for as long as its latency
  s_.frames.clear();
  for (int i = 0; i <= config_.camera.latency_cycles; ++i) capture_frame();
}

void SimTable::place_rod(Team team, RodRole role, double slide, double angle) {
  int k = axis_index(team, role);
  const AxisIds& a = ids_[k];
  double travel = config_.table.rod_type(role).travel;
  slide = std::clamp(slide, -travel, travel);
  d_->qpos[a.slide_qpos] = slide;
  d_->qpos[a.hinge_qpos] = angle;
  d_->qvel[a.slide_dof] = 0;
  d_->qvel[a.hinge_dof] = 0;
  s_.axes[k].slide = {slide, 0};
  s_.axes[k].hinge = {angle, 0};
  s_.commands[k] = RodCommand{};
  s_.commands[k].slide = slide;
  s_.commands[k].angle = angle;
  mj_forward(m_, d_);
  poses_complete_ = true;
}

double SimTable::time() const { return d_->time; }

void SimTable::set_opponent(std::shared_ptr<OpponentPolicy> policy) {
  opponent_ = policy ? std::move(policy) : std::make_shared<HoldCentered>();
}

RodState SimTable::rod_state(int k) const {
  const AxisIds& a = ids_[k];
  return {d_->qpos[a.slide_qpos], d_->qpos[a.hinge_qpos], d_->qvel[a.slide_dof], d_->qvel[a.hinge_dof]};
}

RodStates SimTable::rods(Team team) const {
  RodStates out{};
  for (int i = 0; i < kRodsPerTeam; ++i) out[i] = rod_state(axis_index(team, static_cast<RodRole>(i)));
  return out;
}

BallState SimTable::ball() const {
  const mjtNum* q = d_->qpos + ball_qpos_;
  const mjtNum* v = d_->qvel + ball_dof_;
  return {{q[0], q[1], q[2]}, {v[0], v[1], v[2]}, {v[3], v[4], v[5]}};
}

Observation SimTable::read() {
  Observation o;
  o.time = d_->time;
  // the frame taken latency_cycles ago (the front of the buffer)
  const CameraFrame& f = s_.frames.front();
  o.ball = f.ball;
  o.ball_time = f.time;
  o.rods = rods(Team::Robot);
  if (config_.encoders.slide_noise > 0 || config_.encoders.angle_noise > 0) {
    std::normal_distribution<double> unit(0.0, 1.0);
    for (RodState& r : o.rods) {
      r.slide += config_.encoders.slide_noise * unit(s_.rng);
      r.angle += config_.encoders.angle_noise * unit(s_.rng);
    }
  }
  return o;
}

Observation SimTable::opponent_view() const {
  Observation o;
  o.time = d_->time;
  BallState b = ball();
  o.ball = mirror(Vec2{b.position.x, b.position.y});
  o.ball_time = d_->time;
  o.rods = rods(Team::Opponent);
  RodStates robot = rods(Team::Robot);
  RodStates seen{};
  for (int i = 0; i < kRodsPerTeam; ++i) seen[i] = mirrored(robot[i]);
  o.opponent_rods = seen;
  return o;
}

void SimTable::write(const RodCommands& commands) {
  RodCommands opponent{};
  for (int i = 0; i < kRodsPerTeam; ++i) opponent[i] = s_.commands[kRodsPerTeam + i];
  opponent_->act(opponent_view(), opponent);
  for (int i = 0; i < kRodsPerTeam; ++i) {
    s_.commands[i] = commands[i];
    s_.commands[kRodsPerTeam + i] = opponent[i];
  }
  const double slot = config_.table.physics.timestep;
  const mjtNum* bp = d_->qpos + ball_qpos_;
  const mjtNum* bv = d_->qvel + ball_dof_;
  for (int i = 0; i < substeps_; ++i) {
    const StepSchedule::Slot plan = schedule_.plan({bp[0], bp[1], bp[2]}, {bv[0], bv[1], bv[2]}, axis_kinematics());
    const int n = plan.steps;
    for (int j = 0; j < n; ++j) {
      // the rods that step with the ball: those that can reach it, or of
      // them (contact_steps) those touching it now
      const std::uint32_t coupled =
          config_.table.physics.contact_steps && plan.rods != StepSchedule::kAllRods && free_axes_
              ? touching_rods(plan.rods)
              : plan.rods;
      // a rod at a travel limit is a constraint FreeAxes leaves to MuJoCo:
      // it steps with the ball (a whole step; a partial step when the rod's
      // figures can reach the ball anyway)
      const bool may_free = coupled == 0 && ball_world_;
      const bool may_partial =
          coupled != 0 && coupled != StepSchedule::kAllRods && config_.table.physics.partial_steps;
      // (or, with limit_worlds, steps alone in its rod world)
      const std::uint32_t limited = may_free || may_partial ? rods_at_limits() : 0;
      const bool apart = config_.table.physics.limit_worlds;
      if (may_free && (limited == 0 || apart)) {
        free_step(slot / n, limited);
        ++step_counts_.free_steps;
      } else if (may_partial && ((limited & ~coupled) == 0 || apart)) {
        partial_step(coupled, slot / n, limited & ~coupled);
        ++step_counts_.partial_steps;
      } else {
        use_pairs(plan.rods);
        step(slot / n);
      }
    }
    ++step_counts_.slots;
    step_counts_.refined_slots += n > 1;
    step_counts_.steps += n;
  }
  use_pairs(StepSchedule::kAllRods);  // between cycles the model is whole
  ++s_.cycle;
  capture_frame();
}

std::array<AxisKinematics, 2 * kRodsPerTeam> SimTable::axis_kinematics() const {
  const TableConfig& t = config_.table;
  std::array<AxisKinematics, 2 * kRodsPerTeam> out{};
  for (int k = 0; k < 2 * kRodsPerTeam; ++k) {
    const RodTypeConfig& rt = t.rods[k % kRodsPerTeam];
    const AxisIds& a = ids_[k];
    const RodCommand& c = s_.commands[k];
    out[k] = {d_->qpos[a.slide_qpos], d_->qvel[a.slide_dof], d_->qpos[a.hinge_qpos], d_->qvel[a.hinge_dof],
              std::min(c.force_limit, rt.slide_force_max), std::min(c.torque_limit * t.rotary.torque_scale, rt.torque_max)};
  }
  return out;
}

void SimTable::substep() { step(config_.table.physics.timestep); }

void SimTable::step(double dt) {
  drive(dt);
  if (use_mj_step_) {
    mj_step(m_, d_);
  } else {
    mj_step_live();
  }
  s_.free = false;
  check_goal();
}

void SimTable::free_step(double dt, std::uint32_t limited) {
  drive(dt);
  if (config_.table.physics.rest_steps && ball_at_rest()) {
    ++step_counts_.rest_steps;  // a fixed point of the ball world's step, to within rounding
  } else {
    ball_world_->step(d_, dt);
  }
  step_apart(0, limited, dt);
  d_->time += dt;
  s_.free = true;
  poses_complete_ = false;
  check_goal();
}

bool SimTable::ball_at_rest() const {
  const TableConfig::Physics& ph = config_.table.physics;
  for (int i = 0; i < 6; ++i)
    if (!(std::abs(d_->qvel[ball_dof_ + i]) < ph.rest_speed) || !(std::abs(d_->qacc[ball_dof_ + i]) < ph.rest_acceleration))
      return false;
  return true;
}

BallWorld& SimTable::world(std::unique_ptr<BallWorld>& slot, std::uint32_t rods, bool with_ball) {
  if (!slot) {
    const double step = m_->opt.timestep;  // the checks compare every pair and the model's timestep
    use_pairs(StepSchedule::kAllRods);
    m_->opt.timestep = config_.table.physics.timestep;
    slot = std::make_unique<BallWorld>(config_.table, m_, config_.model_file.string(), rods, with_ball);
    m_->opt.timestep = step;
  }
  return *slot;
}

void SimTable::step_apart(std::uint32_t rods, std::uint32_t limited, double dt) {
  std::uint32_t axes = 0;  // FreeAxes's: axis k's slide and hinge are its 2k and 2k + 1
  for (int k = 0; k < 2 * kRodsPerTeam; ++k) {
    if ((rods >> k) & 1u) continue;
    if ((limited >> k) & 1u) {
      world(rod_worlds_[static_cast<std::size_t>(k)], 1u << k, false).step(d_, dt);
    } else {
      axes |= 3u << (2 * k);
    }
  }
  free_axes_->step(d_, dt, axes);
}

void SimTable::partial_step(std::uint32_t rods, double dt, std::uint32_t limited) {
  BallWorld& w = world(partial_worlds_[rods], rods, true);
  drive(dt);
  w.step(d_, dt);
  step_apart(rods, limited, dt);
  d_->time += dt;
  s_.free = true;
  poses_complete_ = false;
  check_goal();
}

std::uint32_t SimTable::touching_rods(std::uint32_t rods) const {
  const mjtNum* c = d_->qpos + ball_qpos_;
  const double reach = config_.table.ball.radius + config_.table.physics.contact_slack;
  std::uint32_t out = 0;
  for (int k = 0; k < 2 * kRodsPerTeam; ++k) {
    if (!((rods >> k) & 1u)) continue;
    // the rod body's pose from its slide and hinge, as mj_kinematics has it
    // for a body of the world (the contact-step tests of
    // tests/sim/free_steps_test.cc fail when it misses a touching figure)
    const AxisIds& a = ids_[static_cast<std::size_t>(k)];
    const int body = m_->jnt_bodyid[m_->dof_jntid[a.slide_dof]];
    const int hinge = m_->dof_jntid[a.hinge_dof], slide = m_->dof_jntid[a.slide_dof];
    mjtNum pos[3], quat[4], mat[9], axis[3], anchor[3], turn[4], offset[3], moved[3];
    mju_copy3(pos, m_->body_pos + 3 * body);
    mju_copy4(quat, m_->body_quat + 4 * body);
    mju_quat2Mat(mat, quat);
    mju_rotVecMat(axis, m_->jnt_axis + 3 * slide, mat);
    mju_addToScl3(pos, axis, d_->qpos[a.slide_qpos] - m_->qpos0[a.slide_qpos]);
    mju_rotVecMat(axis, m_->jnt_axis + 3 * hinge, mat);
    mju_rotVecMat(anchor, m_->jnt_pos + 3 * hinge, mat);
    mju_addTo3(anchor, pos);
    mju_axisAngle2Quat(turn, axis, d_->qpos[a.hinge_qpos] - m_->qpos0[a.hinge_qpos]);
    mju_mulQuat(quat, turn, quat);
    mju_sub3(offset, pos, anchor);
    mju_rotVecQuat(moved, offset, turn);
    mju_add3(pos, anchor, moved);
    mju_quat2Mat(mat, quat);
    for (int g : rod_live_geoms_[static_cast<std::size_t>(k)]) {
      // a capsule: its centre, its axis (the geom's z) and half length
      mjtNum centre[3], gmat[9], local[9], dir[3];
      mju_rotVecMat(centre, m_->geom_pos + 3 * g, mat);
      mju_addTo3(centre, pos);
      mju_quat2Mat(local, m_->geom_quat + 4 * g);
      mju_mulMatMat(gmat, mat, local, 3, 3, 3);
      dir[0] = gmat[2], dir[1] = gmat[5], dir[2] = gmat[8];
      const mjtNum half = m_->geom_type[g] == mjGEOM_CAPSULE ? m_->geom_size[3 * g + 1] : 0;
      mjtNum rel[3];
      mju_sub3(rel, c, centre);
      const mjtNum along = std::clamp(mju_dot3(rel, dir), -half, half);
      mju_addToScl3(rel, dir, -along);
      // a geom of another shape: its bounding sphere
      const mjtNum size = m_->geom_type[g] == mjGEOM_CAPSULE ? m_->geom_size[3 * g] : m_->geom_rbound[g];
      if (mju_norm3(rel) < reach + size) {
        out |= 1u << k;
        break;
      }
    }
  }
  return out;
}

std::uint32_t SimTable::rods_at_limits() const {
  const std::uint32_t axes = free_axes_->at_limits(d_);
  std::uint32_t rods = 0;
  for (int k = 0; k < 2 * kRodsPerTeam; ++k)
    if ((axes >> (2 * k)) & 3u) rods |= 1u << k;
  return rods;
}

void SimTable::drive(double dt) {
  const TableConfig& t = config_.table;
  m_->opt.timestep = dt;
  for (int k = 0; k < 2 * kRodsPerTeam; ++k) {
    const RodTypeConfig& rt = t.rods[k % kRodsPerTeam];
    const RodCommand& c = s_.commands[k];
    const AxisIds& a = ids_[k];
    SimState::Axis& ax = s_.axes[k];
    double slide_target = std::clamp(c.slide, -rt.travel, rt.travel);
    const TrapezoidProfile slide0 = ax.slide, hinge0 = ax.hinge;
    ax.slide.step(slide_target, std::min(c.slide_speed, rt.slide_speed), std::min(c.slide_accel, rt.slide_accel),
                  dt);
    ax.hinge.step(c.angle, std::min(c.angle_speed, t.rotary.speed), std::min(c.angle_accel, t.rotary.accel), dt);
    // the servo tracks the reference at the middle of the step: MuJoCo's
    // semi-implicit Euler applies this step's force over the whole step, so
    // the end-of-step reference would make the rod lead by a step (a
    // trajectory that depended on the step size; see StepSchedule)
    d_->ctrl[a.slide_act] = servo_control(midpoint(slide0, ax.slide), slide_kp_[k], slide_kv_[k],
                                          d_->qpos[a.slide_qpos], d_->qvel[a.slide_dof],
                                          std::min(c.force_limit, rt.slide_force_max), rt.slide_speed);
    d_->ctrl[a.hinge_act] = servo_control(midpoint(hinge0, ax.hinge), hinge_kp_[k], hinge_kv_[k],
                                          d_->qpos[a.hinge_qpos], d_->qvel[a.hinge_dof],
                                          std::min(c.torque_limit * t.rotary.torque_scale, rt.torque_max), t.rotary.speed);
  }
}

void SimTable::mj_step_live() {
  live_step(m_, d_, live_geoms_, goal_site_);  // check_goal reads the goal sites
  poses_complete_ = false;
}

// a geom's or site's world pose from its body's, as mj_kinematics computes it
void SimTable::pose_geom(int g) {
  mj_local2Global(d_, d_->geom_xpos + 3 * g, d_->geom_xmat + 9 * g, m_->geom_pos + 3 * g, m_->geom_quat + 4 * g,
                  m_->geom_bodyid[g], m_->geom_sameframe[g]);
}

void SimTable::pose_site(int i) {
  mj_local2Global(d_, d_->site_xpos + 3 * i, d_->site_xmat + 9 * i, m_->site_pos + 3 * i, m_->site_quat + 4 * i,
                  m_->site_bodyid[i], m_->site_sameframe[i]);
}

void SimTable::complete_poses() {
  if (poses_complete_) return;
  if (s_.free) {
    // free steps moved the bodies without posing them: the current poses
    mj_kinematics(m_, d_);
    mj_comPos(m_, d_);
    mj_camlight(m_, d_);
    poses_complete_ = true;
    return;
  }
  for (int g = 0; g < m_->ngeom; ++g) pose_geom(g);
  for (int i = 0; i < m_->nsite; ++i) pose_site(i);
  mj_camlight(m_, d_);
  poses_complete_ = true;
}

mjData* SimTable::data() {
  complete_poses();
  return d_;
}

void SimTable::check_goal() {
  if (s_.goal != GoalEvent::None) return;
  const mjtNum* p = d_->qpos + ball_qpos_;
  for (int g = 0; g < 2; ++g) {
    int id = goal_site_[g];
    const mjtNum* c = d_->site_xpos + 3 * id;
    const mjtNum* h = m_->site_size + 3 * id;
    if (std::abs(p[0] - c[0]) <= h[0] && std::abs(p[1] - c[1]) <= h[1] && std::abs(p[2] - c[2]) <= h[2]) {
      s_.goal = g == 0 ? GoalEvent::OpponentScored : GoalEvent::RobotScored;
      return;
    }
  }
}

bool SimTable::ball_out_of_play() const {
  const TableConfig& t = config_.table;
  const mjtNum* p = d_->qpos + ball_qpos_;
  double mx = t.field.length / 2 + t.field.goal_depth + t.field.wall_thickness + config_.out_of_play.margin;
  double my = t.field.width / 2 + t.field.wall_thickness + config_.out_of_play.margin;
  return std::abs(p[0]) > mx || std::abs(p[1]) > my || p[2] < config_.out_of_play.min_z ||
         p[2] > config_.out_of_play.max_z || !std::isfinite(p[0] + p[1] + p[2]);
}

void SimTable::capture_frame() {
  const TableConfig& t = config_.table;
  CameraFrame f;
  f.time = d_->time;
  const mjtNum* p = d_->qpos + ball_qpos_;
  // the camera sees the playing field only, and a ball while part of it is
  // over the field (wholly behind a goal line, it is in the goal); a ball
  // that has scored has dropped into the goal and is not seen again, even
  // when the simulated one bounces back out; a frame may be dropped
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> n(0.0, config_.camera.noise_sigma);
  bool dropped = u(s_.rng) < config_.camera.drop_probability;
  double nx = n(s_.rng), ny = n(s_.rng);
  bool on_field = std::abs(p[0]) < t.goal_line() && std::abs(p[1]) <= t.field.width / 2 &&
                  p[2] > -t.ball.radius;
  if (!dropped && on_field && s_.goal == GoalEvent::None) f.ball = Vec2{p[0] + nx, p[1] + ny};
  s_.frames.push_back(f);
  while (static_cast<int>(s_.frames.size()) > config_.camera.latency_cycles + 1) s_.frames.pop_front();
}

SimState SimTable::save() const {
  SimState st = s_;
  mjData* d = nullptr;
  {
    std::lock_guard<std::mutex> lock(saved_->mutex);
    if (!saved_->free.empty()) {
      d = saved_->free.back();
      saved_->free.pop_back();
    }
  }
  if (!d) d = mj_makeData(m_);
  copy_state(d, m_, d_);
  st.mj = std::shared_ptr<const mjData>(d, [pool = saved_](const mjData* released) {
    mjData* r = const_cast<mjData*>(released);
    {
      std::lock_guard<std::mutex> lock(pool->mutex);
      if (pool->free.size() < DataPool::kKeep) {
        pool->free.push_back(r);
        return;
      }
    }
    mj_deleteData(r);
  });
  return st;
}

void SimTable::restore(const SimState& st) {
  if (!st.mj) throw std::invalid_argument("SimTable::restore: empty state");
  if (st.mj->nbuffer != d_->nbuffer)
    throw std::invalid_argument("SimTable::restore: state was saved from a different model");
  // copying the whole mjData but its scratch stack (not mj_forward after a partial copy) keeps the
  // solver's inputs exactly as they were: the continuation is bit for bit
  copy_state(d_, m_, st.mj.get());
  poses_complete_ = false;  // the saved poses may be a step's partial ones
  s_ = st;
  s_.mj.reset();
}

}  // namespace kicker
