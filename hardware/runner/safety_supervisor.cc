#include "kicker/hardware/runner/safety_supervisor.h"

#include <algorithm>
#include <cmath>

namespace kicker {

const char* safety_state_name(SafetyState s) {
  switch (s) {
    case SafetyState::Active: return "active";
    case SafetyState::SafePose: return "safe_pose";
    case SafetyState::Holding: return "holding";
    case SafetyState::QuickStop: return "quick_stop";
    case SafetyState::Disabled: return "disabled";
  }
  return "?";
}

const char* safety_cause_name(SafetyCause c) {
  switch (c) {
    case SafetyCause::None: return "none";
    case SafetyCause::CommandTimeout: return "command_timeout";
    case SafetyCause::CameraStale: return "camera_stale";
    case SafetyCause::BallLost: return "ball_lost";
    case SafetyCause::BusOff: return "bus_off";
    case SafetyCause::TransmitFailed: return "transmit_failed";
    case SafetyCause::HeartbeatLost: return "heartbeat_lost";
    case SafetyCause::DriveFault: return "drive_fault";
    case SafetyCause::EmergencyStop: return "emergency_stop";
    case SafetyCause::Recovered: return "recovered";
  }
  return "?";
}

bool voltage_lost(const AxisFeedback& f) {
  using cia402::State;
  const bool powered = f.state == State::ReadyToSwitchOn || f.state == State::SwitchedOn ||
                       f.state == State::OperationEnabled || f.state == State::QuickStopActive;
  return powered && !(f.statusword & cia402::kSwVoltageEnabled);
}

SafetySupervisor::SafetySupervisor(const SafetyConfig& config, const DrivesConfig& drives)
    : config_(config), drives_(drives) {}

namespace {

// a limit as asked (+inf or more = the axis's own), never above the axis's
double limit(double asked, double axis_max) { return std::min(std::abs(asked), axis_max); }

}  // namespace

std::optional<RodCommand> SafetySupervisor::clamp(RodRole rod, const RodCommand& c) const {
  // targets must be numbers; limits may be +inf ("as fast as the drive can") but not NaN
  if (!std::isfinite(c.slide) || !std::isfinite(c.angle)) return std::nullopt;
  for (double l : {c.slide_speed, c.slide_accel, c.angle_speed, c.angle_accel, c.force_limit, c.torque_limit})
    if (std::isnan(l)) return std::nullopt;
  const AxisConfig& s = drives_.axis(rod, AxisKind::Slide);
  const AxisConfig& t = drives_.axis(rod, AxisKind::Turn);
  RodCommand out;
  out.slide = s.position_limited ? std::clamp(c.slide, s.min_position, s.max_position) : c.slide;
  out.angle = t.position_limited ? std::clamp(c.angle, t.min_position, t.max_position) : c.angle;
  out.slide_speed = limit(c.slide_speed, s.max_speed);
  out.slide_accel = limit(c.slide_accel, s.max_accel);
  out.force_limit = limit(c.force_limit, s.max_force);
  out.angle_speed = limit(c.angle_speed, t.max_speed);
  out.angle_accel = limit(c.angle_accel, t.max_accel);
  out.torque_limit = limit(c.torque_limit, t.max_force);
  return out;
}

SafetyCause SafetySupervisor::hard_fault(const SafetyInputs& in) const {
  if (in.emergency_stop) return SafetyCause::EmergencyStop;
  if (in.bus == BusState::BusOff) return SafetyCause::BusOff;
  if (refused_ >= config_.transmit_fail_cycles) return SafetyCause::TransmitFailed;
  for (AxisHealth h : in.health) {
    if (h == AxisHealth::BusOff) return SafetyCause::BusOff;
    if (h == AxisHealth::HeartbeatLost) return SafetyCause::HeartbeatLost;
    if (h == AxisHealth::Fault || h == AxisHealth::ConfigFailed) return SafetyCause::DriveFault;
  }
  return SafetyCause::None;
}

RodCommands SafetySupervisor::hold_at(const RodStates& rods) const {
  RodCommands out{};
  for (int i = 0; i < kRodsPerTeam; ++i) {
    const RodRole rod = static_cast<RodRole>(i);
    RodCommand c;
    c.slide = rods[i].slide;
    c.angle = rods[i].angle;
    out[i] = *clamp(rod, c);
  }
  return out;
}

RodCommands SafetySupervisor::safe_pose() const {
  RodCommands out{};
  for (int i = 0; i < kRodsPerTeam; ++i) {
    const RodRole rod = static_cast<RodRole>(i);
    const AxisConfig& s = drives_.axis(rod, AxisKind::Slide);
    const AxisConfig& t = drives_.axis(rod, AxisKind::Turn);
    const double f = config_.safe_speed_fraction;
    RodCommand c;
    c.slide = config_.safe_slide;
    c.angle = config_.safe_angle;
    c.slide_speed = f * s.max_speed;
    c.slide_accel = f * s.max_accel;
    c.angle_speed = f * t.max_speed;
    c.angle_accel = f * t.max_accel;
    out[i] = *clamp(rod, c);
  }
  return out;
}

void SafetySupervisor::enter(SafetyState s, SafetyCause cause, double t, SafetyDecision& d) {
  if (s == state_) return;
  state_ = s;
  d.cause = cause;
  if (cause != SafetyCause::None) last_cause_ = cause;
  if (s == SafetyState::QuickStop) stop_since_ = t;
}

SafetyDecision SafetySupervisor::supervise(const RodCommands* wanted, const SafetyInputs& in) {
  last_in_ = in;
  SafetyDecision d;

  // the Player's command, clamped: fresh only if every rod's is valid
  bool fresh = wanted != nullptr;
  RodCommands clamped{};
  for (int i = 0; fresh && i < kRodsPerTeam; ++i) {
    std::optional<RodCommand> c = clamp(static_cast<RodRole>(i), (*wanted)[i]);
    if (c) clamped[i] = *c;
    else fresh = false;
  }
  if (fresh) {
    missed_ = 0;
    last_ = clamped;
    have_last_ = true;
  } else {
    ++missed_;
  }

  refused_ = in.transmit_failed ? refused_ + 1 : 0;

  // hard faults: quick stop, then disabled; left only by recover()
  const SafetyCause fault = hard_fault(in);
  if (fault != SafetyCause::None && state_ != SafetyState::QuickStop && state_ != SafetyState::Disabled)
    enter(SafetyState::QuickStop, fault, in.time, d);
  else if (missed_ >= config_.command_timeout_cycles + config_.hold_cycles && state_ != SafetyState::Disabled)
    enter(SafetyState::QuickStop, SafetyCause::CommandTimeout, in.time, d);
  if (state_ == SafetyState::QuickStop && in.time - stop_since_ >= config_.stop_seconds - 1e-9)
    enter(SafetyState::Disabled, last_cause_, in.time, d);
  if (state_ == SafetyState::QuickStop || state_ == SafetyState::Disabled) {
    d.commands = hold_at(in.rods);
    d.quick_stop = state_ == SafetyState::QuickStop;
    d.enable = state_ == SafetyState::QuickStop;
    d.ball_unknown = true;
    d.state = state_;
    return d;
  }

  // no fresh command: repeat the last one, then hold where the rods are
  if (missed_ >= config_.command_timeout_cycles) {
    if (state_ != SafetyState::Holding) held_ = hold_at(in.rods);
    enter(SafetyState::Holding, SafetyCause::CommandTimeout, in.time, d);
    d.commands = held_;
    d.state = state_;
    return d;
  }

  // the camera: stale frames or no ball → the safe pose until it sees the ball
  const auto older = [&](const std::optional<double>& t) { return !t || in.time - *t > config_.camera_stale + 1e-9; };
  const SafetyCause blind =
      older(in.last_frame) ? SafetyCause::CameraStale : older(in.last_ball) ? SafetyCause::BallLost : SafetyCause::None;
  if (blind != SafetyCause::None) {
    enter(SafetyState::SafePose, blind, in.time, d);
    d.commands = safe_pose();
    d.ball_unknown = true;
    d.state = state_;
    return d;
  }

  enter(SafetyState::Active, SafetyCause::None, in.time, d);
  d.commands = have_last_ ? last_ : hold_at(in.rods);
  d.state = state_;
  return d;
}

bool SafetySupervisor::recover() {
  if (state_ != SafetyState::QuickStop && state_ != SafetyState::Disabled) return true;
  if (hard_fault(last_in_) != SafetyCause::None) return false;
  state_ = SafetyState::Holding;
  last_cause_ = SafetyCause::Recovered;
  held_ = hold_at(last_in_.rods);
  missed_ = std::max(missed_, config_.command_timeout_cycles);  // play resumes with the next fresh command
  return true;
}

}  // namespace kicker
