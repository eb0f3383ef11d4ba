#include "kicker/hardware/virtual_table/virtual_table.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "kicker/env/opponents/registry.h"
#include "kicker/env/sim/mjcf_writer.h"
#include "kicker/hardware/camera/calibrate.h"
#include "kicker/hardware/camera/memory_frame_source.h"
#include "kicker/hardware/camera/sim_frame_source.h"
#include "kicker/hardware/virtual_table/axis_motion.h"
#include "kicker/hardware/virtual_table/delayed_camera.h"
#include "kicker/hardware/camera/pixel_noise.h"
#include "kicker/hardware/virtual_table/referee.h"

namespace kicker {

double VirtualTable::axis_inertia(const TableConfig& t, const AxisConfig& a) {
  if (a.kind == AxisKind::Slide) return rod_inertial(t, a.rod).mass + t.servo.slide_armature;
  return hinge_inertia(t, a.rod);
}

struct VirtualTable::Impl {
  Impl(const VirtualTableConfig& c, InProcessBus& bus, ManualClock& clk)
      : sim(c.env.sim),
        referee(c.env, c.serve_delay, c.startup_seconds),
        camera(sim, c.camera.source.width, c.camera.source.height, c.env.sim.camera.latency_cycles, c.pixel_noise,
               c.render_samples),
        clock(clk) {
    opponent = default_opponent_factory()(c.env);
    sim.set_opponent(opponent);
    for (int i = 0; i < kAxes; ++i) {
      const AxisConfig& a = c.drives.axes[static_cast<std::size_t>(i)];
      ports[static_cast<std::size_t>(i)] = bus.attach("drive." + a.name);
      auto& d = drives[static_cast<std::size_t>(i)];
      d = std::make_unique<FakeCia402Drive>(FakeCia402Drive::params_for(a, axis_inertia(sim.table(), a)),
                                            *ports[static_cast<std::size_t>(i)]);
      d->set_external_motion(true);
    }
    steps = static_cast<int>(std::lround(c.env.sim.control_period / c.drive_step));
  }

  SimTable sim;
  std::shared_ptr<OpponentPolicy> opponent;
  std::array<std::unique_ptr<CanTransport>, kAxes> ports;
  std::array<std::unique_ptr<FakeCia402Drive>, kAxes> drives;
  std::array<AxisFollower, kAxes> followers{};
  Referee referee;
  DelayedCamera camera;
  cv::RNG calibration_rng;
  ManualClock& clock;
  int steps = 20;
  double start_time = 0;        // sim time at reset()
  double clock_at_start = 0;    // the clock then
  bool rendering = true;
  bool refereeing = true;
  std::function<void(const SimTable&)> on_frame;
};

namespace {

// the encoders read the simulated rods (SI → counts)
void set_encoders(SimTable& sim, const DrivesConfig& drives, std::array<std::unique_ptr<FakeCia402Drive>, kAxes>& d) {
  const RodStates rods = sim.rods(Team::Robot);
  for (int r = 0; r < kRodsPerTeam; ++r) {
    const RodState& s = rods[static_cast<std::size_t>(r)];
    for (AxisKind k : {AxisKind::Slide, AxisKind::Turn}) {
      const int i = axis_index(static_cast<RodRole>(r), k);
      const AxisConfig& a = drives.axes[static_cast<std::size_t>(i)];
      const bool slide = k == AxisKind::Slide;
      d[static_cast<std::size_t>(i)]->set_actual(counts_from_si(a, slide ? s.slide : s.angle),
                                                 a.direction * a.counts_per_unit * (slide ? s.slide_velocity : s.angle_velocity));
    }
  }
}

}  // namespace

VirtualTable::VirtualTable(const VirtualTableConfig& config, InProcessBus& bus, ManualClock& clock)
    : config_(config), impl_(std::make_unique<Impl>(config_, bus, clock)) {
  reset(0);
}

VirtualTable::~VirtualTable() = default;

void VirtualTable::set_opponent(const std::string& name, std::uint64_t seed) {
  const auto& names = opponent_names();
  if (std::find(names.begin(), names.end(), name) == names.end())
    throw std::invalid_argument("'" + name + "' is no opponent of env/opponents/registry.h");
  config_.env.opponent = name;
  impl_->opponent = default_opponent_factory()(config_.env);
  impl_->opponent->reset(seed);
  impl_->sim.set_opponent(impl_->opponent);
}

void VirtualTable::reset(std::uint64_t seed) {
  Impl& m = *impl_;
  std::mt19937_64 rng(seed);
  m.sim.reset(rng());
  m.opponent->reset(rng());
  m.referee.reset(rng(), m.sim);
  m.camera.reset(rng());
  m.calibration_rng = cv::RNG(rng());
  m.followers = {};
  for (auto& d : m.drives) d->power_cycle();  // boot-up at the next poll
  set_encoders(m.sim, config_.drives, m.drives);
  stats_ = {};
  m.start_time = m.sim.time();
  m.clock_at_start = m.clock.now();
}

Calibration VirtualTable::calibrate() {
  Impl& m = *impl_;
  const SimState saved = m.sim.save();
  std::vector<cv::Mat> frames = render_calibration_frames(m.sim, config_.camera, config_.camera.detector.background.frames);
  m.sim.restore(saved);
  for (cv::Mat& f : frames) add_pixel_noise(f, config_.pixel_noise, m.calibration_rng);
  MemoryFrameSource source(std::move(frames));
  return calibrate_from_frames(source, config_.camera);
}

// Order within a period [t, t + T] (the runner's master sent its RPDOs and
// SYNC at t, just before this call):
//  1. the clock runs to t + T in drive_step steps, the drives polled at
//     each: at the first step each takes the SYNC of t, applies the RPDO
//     latched before it (the new setpoint) and sends its TPDOs with the
//     encoder as set at the end of the previous period, i.e. the rod at t,
//     the SYNC's time, as a real drive samples at SYNC;
//  2. the drives' targets and limits of step 1 become the rods' commands
//     and the physics runs the period (sim.write: t → t + T);
//  3. the encoders are set to the rods at t + T, sampled by the next SYNC.
// So a setpoint sent at cycle k is reached at the end of period k and
// reported in the TPDO of SYNC k + 1, which the master reads at cycle k + 2.
void VirtualTable::advance() {
  Impl& m = *impl_;
  for (int k = 0; k < m.steps; ++k) {
    m.clock.advance(config_.drive_step);
    for (auto& d : m.drives) d->poll();
  }
  const TableConfig& t = m.sim.table();
  const double period = config_.env.sim.control_period;
  const RodStates now = m.sim.rods(Team::Robot);
  RodCommands commands{};
  for (int r = 0; r < kRodsPerTeam; ++r) {
    const RodRole role = static_cast<RodRole>(r);
    const RodState& s = now[static_cast<std::size_t>(r)];
    const int si = axis_index(role, AxisKind::Slide), ti = axis_index(role, AxisKind::Turn);
    const AxisMotion slide = m.followers[static_cast<std::size_t>(si)].next(
        *m.drives[static_cast<std::size_t>(si)], config_.drives.axes[static_cast<std::size_t>(si)],
        {s.slide, s.slide_velocity}, period, t.rod_type(role).slide_accel);
    const AxisMotion turn = m.followers[static_cast<std::size_t>(ti)].next(
        *m.drives[static_cast<std::size_t>(ti)], config_.drives.axes[static_cast<std::size_t>(ti)],
        {s.angle, s.angle_velocity}, period, t.rotary.accel);
    RodCommand& c = commands[static_cast<std::size_t>(r)];
    c.slide = slide.target;
    c.slide_speed = slide.speed;
    c.slide_accel = slide.accel;
    c.force_limit = slide.force;
    c.angle = turn.target;
    c.angle_speed = turn.speed;
    c.angle_accel = turn.accel;
    c.torque_limit = turn.force;
  }
  m.sim.write(commands);
  set_encoders(m.sim, config_.drives, m.drives);
  if (m.refereeing) m.referee.after_period(m.sim, stats_);
  stats_.sim_seconds = m.sim.time() - m.start_time;
  if (m.rendering) m.camera.capture();
  else m.camera.skip();
  if (m.on_frame) m.on_frame(m.sim);
}

FrameSource& VirtualTable::camera() { return impl_->camera; }
SimTable& VirtualTable::sim() { return impl_->sim; }

FakeCia402Drive& VirtualTable::drive(int axis) {
  if (axis < 0 || axis >= kAxes) throw std::out_of_range("VirtualTable::drive: no axis " + std::to_string(axis));
  return *impl_->drives[static_cast<std::size_t>(axis)];
}

void VirtualTable::set_frame_callback(std::function<void(const SimTable&)> f) { impl_->on_frame = std::move(f); }
void VirtualTable::set_rendering(bool on) { impl_->rendering = on; }
void VirtualTable::set_refereeing(bool on) { impl_->refereeing = on; }
double VirtualTable::period() const { return config_.env.sim.control_period; }
double VirtualTable::to_clock_time(double sim_time) const {
  return impl_->clock_at_start + (sim_time - impl_->start_time);
}

}  // namespace kicker
