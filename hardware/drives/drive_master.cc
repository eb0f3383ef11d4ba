#include "kicker/hardware/drives/drive_master.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "kicker/hardware/drives/axis_scaling.h"
#include "kicker/hardware/drives/pdo.h"
#include "kicker/hardware/drives/sdo.h"

namespace kicker {

using namespace canopen;
using cia402::State;

const char* axis_health_name(AxisHealth h) {
  switch (h) {
    case AxisHealth::Booting: return "booting";
    case AxisHealth::Disabled: return "disabled";
    case AxisHealth::Ok: return "ok";
    case AxisHealth::Fault: return "fault";
    case AxisHealth::HeartbeatLost: return "heartbeat lost";
    case AxisHealth::BusOff: return "bus-off";
    case AxisHealth::ConfigFailed: return "configuration failed";
  }
  return "?";
}

const char* DriveMaster::phase_name(Phase p) {
  switch (p) {
    case Phase::Idle: return "idle";
    case Phase::Resetting: return "resetting";
    case Phase::Configuring: return "configuring";
    case Phase::Starting: return "starting";
    case Phase::Operational: return "operational";
    case Phase::Failed: return "failed";
  }
  return "?";
}

namespace {

std::string hex(std::uint32_t v, int digits) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%0*X", digits, v);
  return buf;
}

std::uint16_t ms(double seconds) {
  return static_cast<std::uint16_t>(std::clamp(std::lround(seconds * 1000.0), 1L, 65535L));
}

}  // namespace

DriveMaster::DriveMaster(const DrivesConfig& config, CanTransport& bus) : config_(config), bus_(bus) {
  axis_of_node_.fill(-1);
  for (int i = 0; i < kAxes; ++i) {
    Axis& a = axes_[static_cast<std::size_t>(i)];
    a.config_ = config_.axes[static_cast<std::size_t>(i)];
    axis_of_node_[a.config_.node_id & 0x7F] = static_cast<std::int8_t>(i);
    build_configuration(a);
  }
}

void DriveMaster::build_configuration(Axis& a) const {
  const AxisConfig& c = a.config_;
  auto add = [&](const ObjectId& o, std::uint32_t v, bool read_back = false) {
    a.configuration_.push_back({o, v, read_back});
  };
  // heartbeats: the drive produces, and watches the master's; what it does
  // without the master (0x1016, 0x6007) is read back: a drive that did not
  // take it would run on after the master died
  add(od::kProducerHeartbeat, ms(config_.drive_heartbeat_period));
  add(od::kConsumerHeartbeat, (std::uint32_t{config_.master_node_id} << 16) | ms(config_.drive_consumer_timeout),
      true);
  add(od::kAbortConnectionOption, static_cast<std::uint32_t>(config_.abort_connection_option), true);
  // limits: current (the thesis's peak motor current), travel, speed, acceleration
  add(od::kMotorRatedCurrent, rated_current_ma(c));
  add(od::kMaxCurrent, current_limit_permille(c, c.max_force));
  if (c.position_limited) {
    std::int32_t lo = to_counts(c, c.min_position), hi = to_counts(c, c.max_position);
    if (lo > hi) std::swap(lo, hi);
    add(od::kSoftwareLimitMin, static_cast<std::uint32_t>(lo));
    add(od::kSoftwareLimitMax, static_cast<std::uint32_t>(hi));
  }
  add(od::kMaxProfileVelocity, speed_to_counts(c, c.max_speed));
  add(od::kMaxAcceleration, accel_to_counts(c, c.max_accel));
  add(od::kMaxDeceleration, accel_to_counts(c, c.max_accel));
  add(od::kProfileVelocity, speed_to_counts(c, c.max_speed));
  add(od::kProfileAcceleration, accel_to_counts(c, c.max_accel));
  add(od::kProfileDeceleration, accel_to_counts(c, c.max_accel));
  // the interpolation period of csp: sync_period in ms (value · 10^−3 s)
  add(od::kInterpolationPeriodValue, static_cast<std::uint8_t>(std::min<long>(std::lround(config_.sync_period * 1000), 255)));
  add(od::kInterpolationPeriodIndex, static_cast<std::uint8_t>(-3));
  const bool csp = config_.mode == DrivesConfig::Mode::CyclicSynchronousPosition;
  add(od::kModesOfOperation, static_cast<std::uint8_t>(csp ? OperationMode::CyclicSynchronousPosition
                                                          : OperationMode::ProfilePosition));
  // the fixed PDO mapping (CiA 301 procedure: invalidate, type, clear,
  // map, count, validate)
  for (const PdoLayout& p : pdo_layouts()) {
    const std::uint32_t cob = cob_id(p.cob_base, c.node_id);
    const std::uint16_t comm = p.communication_index(), map = p.mapping_index();
    add(ObjectId{comm, 1, 4}, cob | od::kPdoCobIdInvalid);
    add(ObjectId{comm, 2, 1}, kSynchronousEverySync);
    add(ObjectId{map, 0, 1}, 0);
    for (int k = 0; k < p.count; ++k)
      add(ObjectId{map, static_cast<std::uint8_t>(k + 1), 4}, mapping_entry(p.objects[static_cast<std::size_t>(k)]));
    add(ObjectId{map, 0, 1}, static_cast<std::uint32_t>(p.count));
    add(ObjectId{comm, 1, 4}, cob);
  }
}

bool DriveMaster::send(const CanFrame& f, double now) {
  // a frame that cannot be queued within a quarter cycle is late anyway
  SendStatus s = bus_.send(f, now + config_.sync_period * 0.25);
  ++stats_.frames_sent;
  if (s != SendStatus::Sent) ++stats_.send_failures;
  if (s == SendStatus::BusOff) bus_state_ = BusState::BusOff;
  return s == SendStatus::Sent;
}

void DriveMaster::start() {
  const double now = bus_.clock().now();
  phase_ = Phase::Resetting;
  failure_.clear();
  boot_deadline_ = now + config_.boot_timeout;
  next_heartbeat_ = now;
  for (Axis& a : axes_) {
    a.booted_ = false;
    a.heartbeat_seen_ = false;
    a.cycles_since_heartbeat_ = 0;
    a.next_sdo_ = 0;
    a.sdo_pending_ = false;
    a.sdo_reading_ = false;
    a.sdo_attempts_ = 0;
    a.emcy_active_ = false;
    a.statusword_ = 0;
    a.feedback_ = AxisFeedback{};
    send(nmt_frame(NmtCommand::ResetCommunication, a.config_.node_id), now);
  }
}

void DriveMaster::fail(const std::string& why) {
  if (phase_ == Phase::Failed) return;
  phase_ = Phase::Failed;
  failure_ = why;
}

void DriveMaster::dispatch(const CanFrame& f) {
  if (f.extended || f.rtr) return;
  const std::int8_t ai = axis_of_node_[node_of(f.id)];
  if (ai < 0) return;
  Axis& a = axes_[static_cast<std::size_t>(ai)];
  const std::uint8_t node = a.config_.node_id;
  const std::uint32_t fn = function_of(f.id);
  if (fn == kHeartbeatBase) {
    auto hb = decode_heartbeat(f);
    if (!hb) return;
    if (hb->state == NmtState::BootUp) {
      a.booted_ = true;
      // a drive that reboots while in use has lost its configuration
      if (phase_ == Phase::Operational)
        fail("node " + hex(node, 2) + " (" + a.config_.name + ") rebooted during operation");
    }
    a.feedback_.nmt = hb->state;
    a.heartbeat_seen_ = true;
    a.cycles_since_heartbeat_ = 0;
  } else if (fn == kEmcyBase) {
    if (auto e = decode_emcy(f)) {
      ++stats_.emcy_received;
      a.emcy_active_ = e->second.error_code != kEmcyNoError;
      a.emcy_code_ = e->second.error_code;
      a.emcy_register_ = e->second.error_register;
    }
  } else if (fn == kSdoTxBase) {
    auto m = decode_sdo_response(f, node);
    if (!m || !a.sdo_pending_ || a.next_sdo_ >= a.configuration_.size()) return;
    const Axis::SdoWrite& w = a.configuration_[a.next_sdo_];
    if (m->index != w.object.index || m->subindex != w.object.subindex) return;
    const std::string what = "node " + hex(node, 2) + " (" + a.config_.name + "): SDO " +
                             (a.sdo_reading_ ? "read of " : "write ") + hex(w.object.index, 4) + ":" +
                             hex(w.object.subindex, 2).substr(2);
    if (m->kind == SdoKind::DownloadResponse && !a.sdo_reading_) {
      a.sdo_pending_ = false;
      a.sdo_attempts_ = 0;
      if (w.read_back) {
        a.sdo_reading_ = true;  // the read follows in advance_boot()
      } else {
        ++a.next_sdo_;
      }
    } else if (m->kind == SdoKind::UploadResponse && a.sdo_reading_) {
      a.sdo_pending_ = false;
      a.sdo_attempts_ = 0;
      a.sdo_reading_ = false;
      const std::uint32_t mask = w.object.size >= 4 ? 0xFFFFFFFFu : (1u << (8 * w.object.size)) - 1;
      if ((m->value & mask) != (w.value & mask)) {
        fail(what + " gave " + std::to_string(m->value & mask) + " after writing " + std::to_string(w.value) +
             ": the drive did not take what it must do without the master; no drive is enabled");
        return;
      }
      ++a.next_sdo_;
    } else if (m->kind == SdoKind::Abort) {
      a.sdo_pending_ = false;
      fail(what + (a.sdo_reading_ ? std::string() : " = " + std::to_string(w.value)) + " aborted with " +
           hex(m->abort_code, 8) + " (" + sdo_abort_text(m->abort_code) + ")");
    }
  } else if (auto t1 = decode_tpdo1(f, node)) {
    a.statusword_ = t1->statusword;
    a.position_counts_ = t1->position_actual;
    a.current_permille_ = t1->current_actual;
    a.tpdo_time_ = f.timestamp;
    a.tpdo_fresh_ = true;
  } else if (auto t2 = decode_tpdo2(f, node)) {
    a.velocity_counts_ = t2->velocity_actual;
    a.drive_error_code_ = t2->error_code;
  }
}

void DriveMaster::send_next_sdo(Axis& a, double now) {
  const Axis::SdoWrite& w = a.configuration_[a.next_sdo_];
  if (a.sdo_reading_) {
    send(sdo_upload_request(a.config_.node_id, w.object.index, w.object.subindex), now);
  } else {
    send(sdo_download_request(a.config_.node_id, w.object.index, w.object.subindex, w.value, w.object.size), now);
  }
  a.sdo_pending_ = true;
  a.sdo_deadline_ = now + config_.sdo_timeout;
  ++a.sdo_attempts_;
}

void DriveMaster::advance_boot(double now) {
  if (phase_ == Phase::Resetting) {
    bool all = std::all_of(axes_.begin(), axes_.end(), [](const Axis& a) { return a.booted_; });
    if (all) phase_ = Phase::Configuring;
  }
  if (phase_ == Phase::Configuring) {
    bool done = true;
    for (Axis& a : axes_) {
      if (a.sdo_pending_ && now > a.sdo_deadline_) {
        if (a.sdo_attempts_ > config_.sdo_retries) {
          const Axis::SdoWrite& w = a.configuration_[a.next_sdo_];
          fail("node " + hex(a.config_.node_id, 2) + " (" + a.config_.name + "): no answer to SDO " +
               (a.sdo_reading_ ? "read of " : "write ") + hex(w.object.index, 4) + ":" + hex(w.object.subindex, 2).substr(2) + " after " +
               std::to_string(a.sdo_attempts_) + " attempts");
          return;
        }
        ++stats_.sdo_retries;
        a.sdo_pending_ = false;
        send_next_sdo(a, now);
      }
      if (!a.sdo_pending_ && a.next_sdo_ < a.configuration_.size()) {
        if (a.sdo_attempts_ == 0) send_next_sdo(a, now);
      }
      if (a.next_sdo_ < a.configuration_.size()) done = false;
    }
    if (phase_ == Phase::Failed) return;
    if (done) {
      phase_ = Phase::Starting;
      for (Axis& a : axes_) send(nmt_frame(NmtCommand::Start, a.config_.node_id), now);
    }
  }
  if (phase_ == Phase::Starting) {
    bool all = std::all_of(axes_.begin(), axes_.end(),
                           [](const Axis& a) { return a.feedback_.nmt == NmtState::Operational; });
    if (all) {
      phase_ = Phase::Operational;
      for (Axis& a : axes_) a.cycles_since_heartbeat_ = 0;
    }
  }
  if ((phase_ == Phase::Resetting || phase_ == Phase::Configuring || phase_ == Phase::Starting) &&
      now > boot_deadline_) {
    std::string missing;
    for (const Axis& a : axes_) {
      const bool ok = phase_ == Phase::Resetting    ? a.booted_
                      : phase_ == Phase::Starting   ? a.feedback_.nmt == NmtState::Operational
                                                    : a.next_sdo_ >= a.configuration_.size();
      if (!ok) missing += (missing.empty() ? "" : ", ") + a.config_.name + " (node " + hex(a.config_.node_id, 2) + ")";
    }
    fail(std::string("boot timed out while ") + phase_name(phase_) + "; waiting for " + missing);
  }
}

void DriveMaster::poll() {
  const double now = bus_.clock().now();
  for (;;) {
    CanEvent e = bus_.receive(0);
    if (e.kind == CanEvent::Kind::None) break;
    if (e.kind == CanEvent::Kind::BusState) {
      bus_state_ = e.state;
    } else {
      dispatch(e.frame);
    }
  }
  if (phase_ == Phase::Idle) return;
  advance_boot(now);
  // the master's heartbeat (consumed by every drive); a failed master falls
  // silent, so that every drive takes its abort-connection action
  if (phase_ == Phase::Failed) return;
  // (one that could not be sent, e.g. while bus-off, is retried at once)
  if (now >= next_heartbeat_ && send(heartbeat_frame(config_.master_node_id, NmtState::Operational), now)) {
    next_heartbeat_ += config_.master_heartbeat_period;
    if (next_heartbeat_ <= now) next_heartbeat_ = now + config_.master_heartbeat_period;
  }
}

void DriveMaster::reset_fault(int axis) {
  for (int i = 0; i < kAxes; ++i) {
    Axis& a = axes_[static_cast<std::size_t>(i)];
    if (axis >= 0 && i != axis) continue;
    const State s = cia402::decode_statusword(a.statusword_);
    if (axis >= 0 || s == State::Fault || s == State::FaultReactionActive || a.emcy_active_) a.fault_reset_step_ = 2;
  }
}

void DriveMaster::update_feedback(Axis& a) {
  AxisFeedback& fb = a.feedback_;
  const AxisConfig& c = a.config_;
  fb.position_counts = a.position_counts_;
  fb.position = from_counts(c, a.position_counts_);
  fb.velocity = velocity_from_counts(c, a.velocity_counts_);
  fb.force = force_from_permille(c, a.current_permille_);
  fb.timestamp = a.tpdo_time_;
  fb.fresh = a.tpdo_fresh_;
  a.tpdo_fresh_ = false;
  fb.statusword = a.statusword_;
  fb.state = cia402::decode_statusword(a.statusword_);
  const bool faulted = fb.state == State::Fault || fb.state == State::FaultReactionActive || a.emcy_active_;
  fb.error_code = faulted ? (a.emcy_active_ ? a.emcy_code_ : a.drive_error_code_) : 0;
  fb.error_register = faulted ? a.emcy_register_ : 0;
  const bool tracking = phase_ == Phase::Operational || phase_ == Phase::Starting;
  if (bus_state_ == BusState::BusOff) {
    fb.health = AxisHealth::BusOff;
  } else if (phase_ == Phase::Failed) {
    fb.health = AxisHealth::ConfigFailed;
  } else if (tracking && a.cycles_since_heartbeat_ > config_.heartbeat_timeout_cycles) {
    fb.health = AxisHealth::HeartbeatLost;
  } else if (faulted) {
    fb.health = AxisHealth::Fault;
  } else if (phase_ != Phase::Operational) {
    fb.health = AxisHealth::Booting;
  } else if (fb.state != State::OperationEnabled) {
    fb.health = AxisHealth::Disabled;
  } else {
    fb.health = AxisHealth::Ok;
  }
}

void DriveMaster::command(Axis& a, const AxisSetpoint& sp) {
  const AxisConfig& c = a.config_;
  const double now = bus_.clock().now();
  const State s = a.feedback_.state;
  // controlword: a requested fault reset first (edge on bit 7), else the next
  // step towards the wanted state
  std::uint16_t cw;
  if (a.fault_reset_step_ == 2) {
    cw = cia402::kCwFaultReset;
    a.fault_reset_step_ = 1;
  } else if (a.fault_reset_step_ == 1) {
    cw = cia402::kCwDisableVoltage;
    a.fault_reset_step_ = 0;
    a.emcy_active_ = false;  // a drive that still has the fault says so again
  } else if (quick_stop_ && enabled_ && (s == State::OperationEnabled || s == State::QuickStopActive)) {
    cw = cia402::kCwQuickStop;
  } else {
    cw = cia402::controlword_towards(s, enabled_ && !quick_stop_);
  }
  // the setpoint: clipped to travel; interpolated (csp) or handed to the
  // drive's profile (pp); held at the actual position until enabled
  double goal = sp.position;
  if (c.position_limited) goal = std::clamp(goal, c.min_position, c.max_position);
  const double vmax = std::min(std::abs(sp.speed_limit), c.max_speed);
  const double amax = std::min(std::abs(sp.accel_limit), c.max_accel);
  const bool following = s == State::OperationEnabled && enabled_ && !quick_stop_;
  std::int32_t target;
  if (config_.mode == DrivesConfig::Mode::CyclicSynchronousPosition) {
    if (following) {
      a.command_ = trapezoid_step(a.command_, goal, vmax, amax, config_.sync_period);
    } else {
      a.command_ = {a.feedback_.position, 0.0};
    }
    target = to_counts(c, a.command_.position);
  } else {
    const std::int32_t want = following ? to_counts(c, goal) : a.position_counts_;
    const std::uint32_t v = speed_to_counts(c, vmax), acc = accel_to_counts(c, amax);
    if (want != a.pp_target_ || v != a.pp_speed_ || acc != a.pp_accel_) {
      a.pp_target_ = want;
      a.pp_speed_ = v;
      a.pp_accel_ = acc;
      a.pp_new_setpoint_ = following;
    }
    // hand-shake: new set-point until the drive acknowledges (bit 12)
    if (a.pp_new_setpoint_ && (a.controlword_ & cia402::kCwNewSetPoint) &&
        (a.statusword_ & cia402::kSwSetPointAcknowledge))
      a.pp_new_setpoint_ = false;
    if (following && a.pp_new_setpoint_) cw |= cia402::kCwNewSetPoint;
    if (following) cw |= cia402::kCwChangeSetImmediately;
    target = a.pp_target_;
    send(encode(c.node_id, Rpdo2{a.pp_speed_, a.pp_accel_}), now);
  }
  a.controlword_ = cw;
  send(encode(c.node_id, Rpdo1{cw, target, current_limit_permille(c, sp.force_limit)}), now);
}

void DriveMaster::read() {
  poll();
  ++stats_.cycles;
  const bool tracking = phase_ == Phase::Operational || phase_ == Phase::Starting;
  for (Axis& a : axes_) {
    if (tracking) ++a.cycles_since_heartbeat_;
    update_feedback(a);
  }
}

void DriveMaster::write(std::span<const AxisSetpoint> setpoints) {
  if (phase_ != Phase::Operational) return;
  const double now = bus_.clock().now();
  for (std::size_t i = 0; i < axes_.size(); ++i)
    command(axes_[i], i < setpoints.size() ? setpoints[i] : AxisSetpoint{axes_[i].feedback_.position});
  send(sync_frame(), now);
}

void DriveMaster::cycle(std::span<const AxisSetpoint> setpoints) {
  read();
  write(setpoints);
}

}  // namespace kicker
