#include "kicker/hardware/drives/fake_cia402_drive.h"

#include <algorithm>
#include <cmath>

#include "kicker/hardware/drives/pdo.h"
#include "kicker/hardware/drives/sdo.h"

namespace kicker {

using namespace canopen;
using cia402::State;

namespace {

constexpr std::uint32_t kDeviceTypeServo402 = 0x00020192;  // CiA 402, servo drive
constexpr std::int64_t kI32Min = std::numeric_limits<std::int32_t>::min();
constexpr std::int64_t kI32Max = std::numeric_limits<std::int32_t>::max();

ObjectId sub(std::uint16_t index, std::uint8_t s, std::uint8_t size) { return ObjectId{index, s, size}; }

bool is_mapping_index(std::uint16_t i) {
  return (i >= od::kRpdoMapping && i <= od::kRpdoMapping + 1) || (i >= od::kTpdoMapping && i <= od::kTpdoMapping + 1);
}
bool is_communication_index(std::uint16_t i) {
  return (i >= od::kRpdoCommunication && i <= od::kRpdoCommunication + 1) ||
         (i >= od::kTpdoCommunication && i <= od::kTpdoCommunication + 1);
}
std::uint16_t communication_of_mapping(std::uint16_t mapping) {
  return static_cast<std::uint16_t>(mapping - 0x200);  // 0x16xx → 0x14xx, 0x1Axx → 0x18xx
}

}  // namespace

FakeCia402Drive::Params FakeCia402Drive::params_for(const AxisConfig& a, double inertia) {
  Params p;
  p.node_id = a.node_id;
  p.accel_per_amp = a.force_per_amp / inertia * a.counts_per_unit;
  p.motor_max_speed = 1.5 * a.max_speed * a.counts_per_unit;
  p.start_position = a.offset_counts;
  p.peak_current_permille = static_cast<std::uint16_t>(std::min(65535.0, std::floor(a.peak_current / a.rated_current * 1000.0)));
  return p;
}

FakeCia402Drive::FakeCia402Drive(const Params& params, CanTransport& bus) : params_(params), bus_(bus) {
  build_dictionary();
  motion_.position = params_.start_position;
  target_ = params_.start_position;
}

void FakeCia402Drive::build_dictionary() {
  const std::uint8_t n = params_.node_id;
  const double vmax = std::isfinite(params_.motor_max_speed) ? params_.motor_max_speed : 2.0e9;
  od_.add(od::kDeviceType, kDeviceTypeServo402, false);
  od_.add(od::kErrorRegister, 0, false);
  od_.add(sub(0x1016, 0, 1), 1, false);
  od_.add(od::kConsumerHeartbeat, 0, true);
  od_.add(od::kProducerHeartbeat, 0, true);
  // PDO communication (sub 1 COB-ID, sub 2 transmission type) and mapping;
  // CiA 301 defaults: PDO1 valid, PDO2 invalid, asynchronous (0xFF)
  for (int i = 0; i < 2; ++i) {
    const auto rc = static_cast<std::uint16_t>(od::kRpdoCommunication + i);
    const auto tc = static_cast<std::uint16_t>(od::kTpdoCommunication + i);
    const std::uint32_t invalid = i == 0 ? 0u : od::kPdoCobIdInvalid;
    od_.add(sub(rc, 0, 1), 2, false);
    od_.add(sub(rc, 1, 4), cob_id(i == 0 ? kRpdo1Base : kRpdo2Base, n) | invalid, true);
    od_.add(sub(rc, 2, 1), 0xFF, true);
    od_.add(sub(tc, 0, 1), 2, false);
    od_.add(sub(tc, 1, 4), cob_id(i == 0 ? kTpdo1Base : kTpdo2Base, n) | invalid, true);
    od_.add(sub(tc, 2, 1), 0xFF, true);
    const auto rm = static_cast<std::uint16_t>(od::kRpdoMapping + i);
    const auto tm = static_cast<std::uint16_t>(od::kTpdoMapping + i);
    od_.add(sub(rm, 0, 1), i == 0 ? 1 : 0, true, false, false, 0, 8);
    od_.add(sub(tm, 0, 1), i == 0 ? 1 : 0, true, false, false, 0, 8);
    for (std::uint8_t s = 1; s <= 8; ++s) {
      od_.add(sub(rm, s, 4), s == 1 && i == 0 ? mapping_entry(od::kControlword) : 0, true);
      od_.add(sub(tm, s, 4), s == 1 && i == 0 ? mapping_entry(od::kStatusword) : 0, true);
    }
  }
  // CiA 402
  od_.add(od::kAbortConnectionOption, 1, true, false, true, 0, 3);
  od_.add(od::kErrorCode, 0, false, true);
  od_.add(od::kControlword, 0, true, true);
  od_.add(od::kStatusword, 0, false, true);
  od_.add(od::kModesOfOperation, 8, true, true, true, 1, 8);
  od_.add(od::kModesOfOperationDisplay, 8, false, true, true);
  od_.add(od::kPositionActual, static_cast<std::uint32_t>(params_.start_position), false, true, true);
  od_.add(od::kVelocityActual, 0, false, true, true);
  od_.add(od::kMaxCurrent, std::min<std::uint32_t>(1000, params_.peak_current_permille), true, true, false, 0,
          params_.peak_current_permille);
  od_.add(od::kMotorRatedCurrent, 1000, true, false, false, 1, kI32Max);
  od_.add(od::kCurrentActual, 0, false, true, true);
  od_.add(od::kTargetPosition, static_cast<std::uint32_t>(params_.start_position), true, true, true);
  od_.add(sub(0x607D, 0, 1), 2, false);
  od_.add(od::kSoftwareLimitMin, 0, true, false, true, kI32Min, kI32Max);
  od_.add(od::kSoftwareLimitMax, 0, true, false, true, kI32Min, kI32Max);
  od_.add(od::kMaxProfileVelocity, static_cast<std::uint32_t>(vmax), true, true);
  od_.add(od::kProfileVelocity, static_cast<std::uint32_t>(vmax / 10), true, true);
  od_.add(od::kProfileAcceleration, 1000000, true, true);
  od_.add(od::kProfileDeceleration, 1000000, true, true);
  od_.add(sub(0x60C2, 0, 1), 2, false);
  od_.add(od::kInterpolationPeriodValue, 1, true);
  od_.add(od::kInterpolationPeriodIndex, static_cast<std::uint8_t>(-3), true, false, true, -128, 63);
  od_.add(od::kMaxAcceleration, 0xFFFFFFFFu, true, false);
  od_.add(od::kMaxDeceleration, 0xFFFFFFFFu, true, false);
  od_.add(kQuickStopDeceleration, 0xFFFFFFFFu, true, false);
}

void FakeCia402Drive::send(const CanFrame& f) { bus_.send(f, bus_.clock().now()); }

void FakeCia402Drive::boot() {
  nmt_ = NmtState::BootUp;
  send(heartbeat_frame(params_.node_id, NmtState::BootUp));
  nmt_ = NmtState::PreOperational;
  master_seen_ = false;
  for (auto& h : has_latched_) h = false;
  next_heartbeat_ = bus_.clock().now();
}

void FakeCia402Drive::power_cycle() {
  od_.reset(0x0000, 0xFFFF);
  od_.set(od::kPositionActual, static_cast<std::uint32_t>(std::llround(motion_.position)));
  state_ = State::NotReadyToSwitchOn;
  motion_.velocity = 0;
  last_controlword_ = 0;
  fault_condition_ = false;
  powered_ = false;
  actual_seen_ = false;
}

void FakeCia402Drive::poll() {
  const double now = bus_.clock().now();
  if (!powered_) {
    powered_ = true;
    motion_time_ = now;
    state_ = State::SwitchOnDisabled;  // transitions 0, 1: self-test done
    boot();
  }
  for (;;) {
    CanEvent e = bus_.receive(0);
    if (e.kind == CanEvent::Kind::None) break;
    if (e.kind == CanEvent::Kind::Frame) handle(e.frame);
  }
  watch_master(now);
  watch_sync(now);
  move_to(now);
  produce_heartbeat(now);
}

void FakeCia402Drive::handle(const CanFrame& f) {
  if (f.extended) return;
  if (auto nmt = decode_nmt(f)) {
    if (nmt->node == 0 || nmt->node == params_.node_id) handle_nmt(nmt->command);
    return;
  }
  if (is_sync(f)) {
    if (nmt_ == NmtState::Operational) on_sync(f.timestamp);
    return;
  }
  if (f.id == cob_id(kSdoRxBase, params_.node_id)) {
    if (nmt_ != NmtState::Stopped) handle_sdo(f);
    return;
  }
  if (auto hb = decode_heartbeat(f)) {
    const std::uint32_t c = od_.raw(od::kConsumerHeartbeat);
    if (hb->node == ((c >> 16) & 0x7F)) {
      master_seen_ = true;
      master_heartbeat_time_ = f.timestamp;
    }
    return;
  }
  if (nmt_ != NmtState::Operational) return;
  for (int i = 0; i < 2; ++i) {
    const auto rc = static_cast<std::uint16_t>(od::kRpdoCommunication + i);
    const std::uint32_t cob = od_.raw(sub(rc, 1, 4));
    if ((cob & od::kPdoCobIdInvalid) || f.id != (cob & 0x7FF)) continue;
    if (od_.raw(sub(rc, 2, 1)) <= 240) {
      latched_[i] = f;  // applied at the next SYNC
      has_latched_[i] = true;
    } else {
      apply_rpdo(i, f);
    }
  }
}

void FakeCia402Drive::handle_nmt(NmtCommand c) {
  switch (c) {
    case NmtCommand::Start:
      nmt_ = NmtState::Operational;
      break;
    case NmtCommand::Stop:
      nmt_ = NmtState::Stopped;
      break;
    case NmtCommand::EnterPreOperational:
      nmt_ = NmtState::PreOperational;
      break;
    case NmtCommand::ResetNode:
      od_.reset(0x0000, 0xFFFF);
      od_.set(od::kPositionActual, static_cast<std::uint32_t>(std::llround(motion_.position)));
      state_ = State::SwitchOnDisabled;
      last_controlword_ = 0;
      boot();
      break;
    case NmtCommand::ResetCommunication:
      od_.reset(0x1000, 0x1FFF);
      boot();
      break;
  }
}

void FakeCia402Drive::handle_sdo(const CanFrame& f) {
  const std::uint8_t n = params_.node_id;
  auto m = decode_sdo_request(f, n);
  if (!m) return;
  auto abort = [&](std::uint32_t code) { send(sdo_abort(n, m->index, m->subindex, code, true)); };
  switch (m->kind) {
    case SdoKind::UploadRequest: {
      std::uint32_t value = 0;
      std::uint8_t size = 0;
      if (std::uint32_t code = od_.read(m->index, m->subindex, value, size)) return abort(code);
      send(sdo_upload_response(n, m->index, m->subindex, value, size));
      return;
    }
    case SdoKind::DownloadRequest: {
      // PDO rules (CiA 301 §7.5.2.35): a mapping changes only while its PDO
      // is invalid and its count is 0; a count is checked entry by entry;
      // a valid PDO's COB-ID cannot change
      if (is_mapping_index(m->index)) {
        const std::uint32_t cob = od_.raw(sub(communication_of_mapping(m->index), 1, 4));
        if (!(cob & od::kPdoCobIdInvalid)) return abort(kSdoAbortState);
        if (m->subindex > 0 && od_.raw(sub(m->index, 0, 1)) != 0) return abort(kSdoAbortState);
        if (m->subindex == 0 && m->value > 0) {
          const bool receive = m->index < od::kTpdoMapping;
          unsigned bits = 0;
          for (std::uint8_t s = 1; s <= m->value && s <= 8; ++s) {
            const std::uint32_t e = od_.raw(sub(m->index, s, 4));
            const auto* entry = od_.find(static_cast<std::uint16_t>(e >> 16), static_cast<std::uint8_t>(e >> 8));
            if (!entry || !entry->mappable || (receive && !entry->writable) || (e & 0xFF) != 8u * entry->size)
              return abort(kSdoAbortNotMappable);
            bits += e & 0xFF;
          }
          if (bits > 64) return abort(0x06040042);  // mapped objects exceed the PDO length
        }
      }
      if (is_communication_index(m->index) && m->subindex == 1) {
        const std::uint32_t cob = od_.raw(sub(m->index, 1, 4));
        if (!(cob & od::kPdoCobIdInvalid) && !(m->value & od::kPdoCobIdInvalid) && (m->value & 0x7FF) != (cob & 0x7FF))
          return abort(kSdoAbortRange);
      }
      if (m->index == od::kModesOfOperation.index && m->value != 1 && m->value != 8) return abort(kSdoAbortRange);
      // a drive without the feature confirms the write and keeps its value
      const bool ignored = ignored_write_ && ignored_write_->index == m->index &&
                           ignored_write_->subindex == m->subindex;
      if (!ignored)
        if (std::uint32_t code = od_.write(m->index, m->subindex, m->value, m->size)) return abort(code);
      if (m->index == od::kModesOfOperation.index) od_.set(od::kModesOfOperationDisplay, m->value);
      send(sdo_download_response(n, m->index, m->subindex));
      if (m->index == od::kControlword.index) after_controlword();
      return;
    }
    case SdoKind::Abort:
      return;  // the client gave up; nothing is pending on a server of expedited transfers
    default:
      return abort(kSdoAbortCommand);  // segmented and block transfers are not supported
  }
}

void FakeCia402Drive::apply_rpdo(int pdo, const CanFrame& f) {
  const auto map = static_cast<std::uint16_t>(od::kRpdoMapping + pdo);
  const auto count = od_.raw(sub(map, 0, 1));
  std::size_t at = 0;
  for (std::uint8_t s = 1; s <= count; ++s) {
    const std::uint32_t e = od_.raw(sub(map, s, 4));
    const std::size_t bytes = (e & 0xFF) / 8;
    if (at + bytes > f.length) return;  // shorter than mapped: ignored
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < bytes; ++i) v |= std::uint32_t{f.data[at + i]} << (8 * i);
    od_.write(static_cast<std::uint16_t>(e >> 16), static_cast<std::uint8_t>(e >> 8), v,
              static_cast<std::uint8_t>(bytes));
    at += bytes;
  }
  for (std::uint8_t s = 1; s <= count; ++s)
    if ((od_.raw(sub(map, s, 4)) >> 16) == od::kControlword.index) after_controlword();
}

void FakeCia402Drive::after_controlword() {
  const auto cw = static_cast<std::uint16_t>(od_.raw(od::kControlword));
  const cia402::Command c = cia402::decode_controlword(cw, last_controlword_);
  const State before = state_;
  if (state_ == State::Fault) {
    if (c == cia402::Command::FaultReset && !fault_condition_) {
      state_ = State::SwitchOnDisabled;  // 15
      od_.set(od::kErrorCode, 0);
      send_emcy(kEmcyNoError);
    }
  } else {
    state_ = cia402::device_transition(state_, c);
  }
  if (state_ == State::OperationEnabled && before != State::OperationEnabled)
    target_ = static_cast<std::int32_t>(std::llround(motion_.position));  // enable without a jump
  if (od_.value(od::kModesOfOperation) == 1 && state_ == State::OperationEnabled) {
    if ((cw & cia402::kCwNewSetPoint) && !(last_controlword_ & cia402::kCwNewSetPoint)) {
      target_ = static_cast<std::int32_t>(od_.value(od::kTargetPosition));
      setpoint_ack_ = true;
    }
  }
  if (!(cw & cia402::kCwNewSetPoint)) setpoint_ack_ = false;
  last_controlword_ = cw;
}

void FakeCia402Drive::on_sync(double t) {
  ++syncs_;
  last_sync_ = t;
  sync_armed_ = state_ == State::OperationEnabled && od_.value(od::kModesOfOperation) == 8;
  move_to(t);
  for (int i = 0; i < 2; ++i) {
    if (!has_latched_[i]) continue;
    has_latched_[i] = false;
    apply_rpdo(i, latched_[i]);
  }
  if (od_.value(od::kModesOfOperation) == 8 && state_ == State::OperationEnabled)
    target_ = static_cast<std::int32_t>(od_.value(od::kTargetPosition));
  publish();
  send_tpdos();
}

void FakeCia402Drive::send_tpdos() {
  for (int i = 0; i < 2; ++i) {
    const auto tc = static_cast<std::uint16_t>(od::kTpdoCommunication + i);
    const std::uint32_t cob = od_.raw(sub(tc, 1, 4));
    const std::uint32_t type = od_.raw(sub(tc, 2, 1));
    if ((cob & od::kPdoCobIdInvalid) || type == 0 || type > 240 || syncs_ % static_cast<int>(type) != 0) continue;
    const auto map = static_cast<std::uint16_t>(od::kTpdoMapping + i);
    CanFrame f;
    f.id = cob & 0x7FF;
    std::size_t at = 0;
    for (std::uint8_t s = 1; s <= od_.raw(sub(map, 0, 1)); ++s) {
      const std::uint32_t e = od_.raw(sub(map, s, 4));
      const std::size_t bytes = (e & 0xFF) / 8;
      const std::uint32_t v = od_.raw(ObjectId{static_cast<std::uint16_t>(e >> 16), static_cast<std::uint8_t>(e >> 8),
                                               static_cast<std::uint8_t>(bytes)});
      for (std::size_t b = 0; b < bytes && at < 8; ++b) f.data[at++] = static_cast<std::uint8_t>(v >> (8 * b));
    }
    f.length = static_cast<std::uint8_t>(at);
    send(f);
  }
}

std::uint16_t FakeCia402Drive::statusword() const {
  std::uint16_t sw = cia402::statusword_bits(state_) | cia402::kSwRemote;
  if (state_ == State::OperationEnabled) {
    if (std::abs(motion_.position - target_) < 1.0 && std::abs(motion_.velocity) < 1.0) sw |= cia402::kSwTargetReached;
    const bool pp = od_.value(od::kModesOfOperation) == 1;
    if (pp ? setpoint_ack_ : true) sw |= cia402::kSwSetPointAcknowledge;  // csp: following the command
  }
  if (!voltage_) sw = static_cast<std::uint16_t>(sw & ~cia402::kSwVoltageEnabled);
  return sw;
}

void FakeCia402Drive::publish() {
  od_.set(od::kStatusword, statusword());
  od_.set(od::kPositionActual, static_cast<std::uint32_t>(static_cast<std::int32_t>(std::llround(motion_.position))));
  od_.set(od::kVelocityActual, static_cast<std::uint32_t>(static_cast<std::int32_t>(std::llround(motion_.velocity))));
  const double rated_a = static_cast<double>(od_.raw(od::kMotorRatedCurrent)) / 1000.0;
  const double amps = accel_now_ / params_.accel_per_amp;
  const double permille = std::clamp(amps / rated_a * 1000.0, -32768.0, 32767.0);
  od_.set(od::kCurrentActual, static_cast<std::uint16_t>(static_cast<std::int16_t>(std::lround(permille))));
}

bool FakeCia402Drive::profile_position() const { return od_.value(od::kModesOfOperation) == 1; }

double FakeCia402Drive::target() const {
  double target = target_;
  const auto lo = od_.value(od::kSoftwareLimitMin), hi = od_.value(od::kSoftwareLimitMax);
  if (lo < hi) target = std::clamp(target, static_cast<double>(lo), static_cast<double>(hi));
  return target;
}

double FakeCia402Drive::speed_limit() const {
  double vmax = std::min(static_cast<double>(od_.raw(od::kMaxProfileVelocity)), params_.motor_max_speed);
  if (profile_position()) vmax = std::min(vmax, static_cast<double>(od_.raw(od::kProfileVelocity)));
  return vmax;
}

double FakeCia402Drive::accel_limit() const {
  double amax = static_cast<double>(od_.raw(od::kMaxAcceleration));
  if (profile_position()) amax = std::min(amax, static_cast<double>(od_.raw(od::kProfileAcceleration)));
  return amax;
}

double FakeCia402Drive::max_current() const {
  return static_cast<double>(od_.raw(od::kMaxCurrent)) / 1000.0 * static_cast<double>(od_.raw(od::kMotorRatedCurrent)) /
         1000.0;
}

double FakeCia402Drive::current_accel_limit() const { return max_current() * params_.accel_per_amp; }

double FakeCia402Drive::quick_stop_deceleration() const {
  return std::min(static_cast<double>(od_.raw(kQuickStopDeceleration)), static_cast<double>(od_.raw(od::kMaxDeceleration)));
}

bool FakeCia402Drive::power_stage_on() const {
  return voltage_ && (state_ == State::OperationEnabled || state_ == State::QuickStopActive || state_ == State::FaultReactionActive);
}

void FakeCia402Drive::set_actual(double position_counts, double velocity_counts) {
  const double now = bus_.clock().now();
  const double dt = now - actual_time_;
  accel_now_ = actual_seen_ && dt > 0 && power_stage_on() ? (velocity_counts - motion_.velocity) / dt : 0;
  motion_.position = position_counts;
  motion_.velocity = velocity_counts;
  actual_time_ = now;
  actual_seen_ = true;
}

void FakeCia402Drive::move_to(double t) {
  if (!external_) {
    const double vmax = speed_limit();
    const double amax = std::min(accel_limit(), current_accel_limit());  // the torque the current allows
    const double target = this->target();
    while (motion_time_ < t - 1e-12) {
      const double dt = std::min(params_.step, t - motion_time_);
      const double v0 = motion_.velocity;
      switch (voltage_ ? state_ : State::SwitchOnDisabled) {  // no voltage: no torque
        case State::OperationEnabled:
          motion_ = trapezoid_step(motion_, target, vmax, amax, dt);
          break;
        case State::QuickStopActive: {
          const double a = quick_stop_deceleration();
          const double stop = motion_.position + motion_.velocity * std::abs(motion_.velocity) / (2 * a);
          motion_ = trapezoid_step(motion_, stop, vmax, a, dt);
          break;
        }
        default:
          motion_.velocity = 0;  // power stage off or braking: the motor holds
          break;
      }
      accel_now_ = (motion_.velocity - v0) / dt;
      motion_time_ += dt;
    }
    if (state_ != State::OperationEnabled) accel_now_ = 0;
  }
  // external motor: the owner moved it and set the encoder (set_actual)
  motion_time_ = std::max(motion_time_, t);
  // the fault reaction (stop) is done: enter Fault (transition 14)
  if (state_ == State::FaultReactionActive) state_ = State::Fault;
  od_.set(od::kStatusword, statusword());
}

void FakeCia402Drive::watch_master(double t) {
  const std::uint32_t c = od_.raw(od::kConsumerHeartbeat);
  const double timeout = (c & 0xFFFF) / 1000.0;
  if (!master_seen_ || ((c >> 16) & 0x7F) == 0 || timeout <= 0) return;
  if (t - master_heartbeat_time_ <= timeout) return;
  // heartbeat event: EMCY, then the abort-connection option (0x6007)
  master_seen_ = false;  // monitoring restarts with the next heartbeat
  ++heartbeat_timeouts_;
  switch (od_.value(od::kAbortConnectionOption)) {
    case 1:
      od_.set(od::kErrorCode, kEmcyHeartbeat);
      send_emcy(kEmcyHeartbeat);
      if (state_ != State::Fault) state_ = State::FaultReactionActive;
      break;
    case 2:
      send_emcy(kEmcyHeartbeat);
      state_ = cia402::device_transition(state_, cia402::Command::DisableVoltage);
      break;
    case 3:
      send_emcy(kEmcyHeartbeat);
      state_ = cia402::device_transition(state_, cia402::Command::QuickStop);
      break;
    default:
      send_emcy(kEmcyHeartbeat);
      break;
  }
}

void FakeCia402Drive::produce_heartbeat(double t) {
  const double period = od_.raw(od::kProducerHeartbeat) / 1000.0;
  if (period <= 0 || t < next_heartbeat_) return;
  if (!heartbeat_silent_) send(heartbeat_frame(params_.node_id, nmt_));
  next_heartbeat_ += period;
  if (next_heartbeat_ <= t) next_heartbeat_ = t + period;  // fell behind (a late poll): no burst
}

void FakeCia402Drive::send_emcy(std::uint16_t code) {
  od_.set(od::kErrorRegister, error_register_for(code));
  Emcy e;
  e.error_code = code;
  e.error_register = error_register_for(code);
  send(emcy_frame(params_.node_id, e));
  ++emcy_sent_;
  last_emcy_ = code;
}

void FakeCia402Drive::watch_sync(double t) {
  if (params_.sync_loss_periods <= 0 || !sync_armed_ || state_ != State::OperationEnabled) return;
  const double period = static_cast<double>(od_.raw(od::kInterpolationPeriodValue)) *
                        std::pow(10.0, static_cast<double>(static_cast<std::int8_t>(od_.raw(od::kInterpolationPeriodIndex))));
  if (period <= 0 || t - last_sync_ <= params_.sync_loss_periods * period) return;
  // the master is gone (bus-off, a hung loop): the fault reaction stops the motor
  sync_armed_ = false;
  ++sync_losses_;
  od_.set(od::kErrorCode, kEmcySyncLost);
  send_emcy(kEmcySyncLost);
  state_ = State::FaultReactionActive;
}

void FakeCia402Drive::raise_fault(std::uint16_t code) {
  fault_condition_ = true;
  od_.set(od::kErrorCode, code);
  send_emcy(code);
  if (state_ != State::Fault) state_ = State::FaultReactionActive;
}

void FakeCia402Drive::clear_fault_condition() { fault_condition_ = false; }

}  // namespace kicker
