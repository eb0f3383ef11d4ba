// DriveMaster: the CANopen master of the robot's eight CiA 402 drives. It
// boots them (NMT reset communication → boot-up → SDO configuration of
// heartbeats, limits incl. max current 0x6073, mode and the fixed PDO
// mapping of pdo.h → NMT start), produces its heartbeat and consumes the
// drives', sequences the 402 state machine to Operation enabled, and every
// control cycle (one SYNC per 20 ms) turns SI setpoints into RPDOs and TPDOs
// into SI feedback with a health status per axis.
//
// Drives that stop without the master: the boot writes each drive's
// consumer heartbeat (0x1016:01, watching the master's heartbeat) and its
// abort-connection option (0x6007, quick stop by default), reads both back
// and fails the boot (no drive is enabled) when a drive did not take them.
// When the boot fails or a drive reboots in operation, the master stops
// commanding and stops its heartbeat: the drives then take their abort-
// connection action within their consumer timeout; so do they when the
// master's process dies. Nothing blocks and nothing allocates in cycle(): the time is the
// transport's clock, so tests run it on a ManualClock. Use:
//   master.start();                       // once
//   every cycle: master.cycle(setpoints); read master.axis(i).feedback()
//   (or master.read(); use the feedback; master.write(setpoints))
//   between cycles (optional, speeds the boot up): master.poll();
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "kicker/hardware/can/can_transport.h"
#include "kicker/hardware/drives/canopen.h"
#include "kicker/hardware/drives/cia402.h"
#include "kicker/hardware/drives/drive_config.h"
#include "kicker/hardware/drives/objects.h"
#include "kicker/hardware/drives/trajectory.h"

namespace kicker {

// what one axis should do this cycle (SI at the rod; limits are clipped to
// the axis's hardware limits; +inf = the hardware limit)
struct AxisSetpoint {
  static constexpr double kMax = std::numeric_limits<double>::infinity();
  double position = 0;        // m (slide) or rad (turn)
  double speed_limit = kMax;  // m/s or rad/s
  double accel_limit = kMax;  // m/s² or rad/s²
  double force_limit = kMax;  // N or N·m: the "peak motor current" (0x6073)
};

enum class AxisHealth {
  Booting,        // not yet configured and operational
  Disabled,       // operational, 402 state machine not (yet) in Operation enabled
  Ok,             // Operation enabled, following setpoints
  Fault,          // the drive reports a fault (statusword or EMCY); see error_code
  HeartbeatLost,  // no heartbeat for more than heartbeat_timeout_cycles cycles
  BusOff,         // the master's CAN controller is bus-off
  ConfigFailed,   // boot failed (see DriveMaster::failure())
};
const char* axis_health_name(AxisHealth h);

struct AxisFeedback {
  double position = 0;          // m or rad, from 0x6064
  double velocity = 0;          // m/s or rad/s, from 0x606C
  double force = 0;             // N or N·m, from the actual current 0x6078
  std::int32_t position_counts = 0;
  double timestamp = 0;         // s, when the last TPDO1 arrived
  bool fresh = false;           // a TPDO1 arrived since the previous cycle
  AxisHealth health = AxisHealth::Booting;
  std::uint16_t error_code = 0;      // Fault: the EMCY / 0x603F code
  std::uint8_t error_register = 0;   // Fault: 0x1001 from the EMCY
  std::uint16_t statusword = 0;                          // as received (TPDO1)
  cia402::State state = cia402::State::Unknown;         // from the statusword
  canopen::NmtState nmt = canopen::NmtState::BootUp;   // from the heartbeat
};

// one drive as the master sees it
class Axis {
 public:
  const AxisConfig& config() const { return config_; }
  const AxisFeedback& feedback() const { return feedback_; }
  AxisHealth health() const { return feedback_.health; }
  int heartbeat_age_cycles() const { return cycles_since_heartbeat_; }

 private:
  friend class DriveMaster;
  struct SdoWrite {
    canopen::ObjectId object;
    std::uint32_t value;
    bool read_back = false;  // read after the write; another value fails the boot
  };

  AxisConfig config_;
  AxisFeedback feedback_;
  std::vector<SdoWrite> configuration_;  // the SDO writes of the boot, in order
  std::size_t next_sdo_ = 0;
  bool sdo_pending_ = false;
  bool sdo_reading_ = false;             // the pending request reads back configuration_[next_sdo_]
  double sdo_deadline_ = 0;
  int sdo_attempts_ = 0;
  bool booted_ = false;
  bool heartbeat_seen_ = false;
  int cycles_since_heartbeat_ = 0;
  std::uint16_t statusword_ = 0;
  std::int32_t position_counts_ = 0;
  std::int32_t velocity_counts_ = 0;
  std::int16_t current_permille_ = 0;
  std::uint16_t drive_error_code_ = 0;  // 0x603F from TPDO2
  bool emcy_active_ = false;
  std::uint16_t emcy_code_ = 0;
  std::uint8_t emcy_register_ = 0;
  double tpdo_time_ = 0;
  bool tpdo_fresh_ = false;
  MotionState command_{};                // csp: the interpolated setpoint (SI)
  int fault_reset_step_ = 0;             // 2: send the edge, 1: release bit 7
  std::int32_t pp_target_ = 0;
  std::uint32_t pp_speed_ = 0, pp_accel_ = 0;
  bool pp_new_setpoint_ = false;
  std::uint16_t controlword_ = 0;        // last sent
};

class DriveMaster {
 public:
  enum class Phase { Idle, Resetting, Configuring, Starting, Operational, Failed };
  static const char* phase_name(Phase p);

  struct Stats {
    std::uint64_t cycles = 0;
    std::uint64_t frames_sent = 0;
    std::uint64_t send_failures = 0;  // sends that were not Sent (bus-off, full queue)
    std::uint64_t sdo_retries = 0;
    std::uint64_t emcy_received = 0;
  };

  DriveMaster(const DrivesConfig& config, CanTransport& bus);

  // begins the boot; progress is made in poll() and cycle()
  void start();
  // handles received frames, advances the boot and checks its timeouts
  void poll();
  // one control cycle: read() then write(). `setpoints` has one entry per
  // axis (axis_index order); ignored until Operational.
  void cycle(std::span<const AxisSetpoint> setpoints);
  // the two halves of a cycle, for a loop that runs its controllers in
  // between (ros2_control's read → update → write): read() takes what was
  // received (the TPDOs answering the previous SYNC) into the feedback;
  // write() sends the RPDOs and this cycle's SYNC. Once each per cycle.
  void read();
  void write(std::span<const AxisSetpoint> setpoints);

  // asks for Operation enabled on every axis (or for Switch on disabled)
  void set_enabled(bool enabled) { enabled_ = enabled; }
  bool enabled() const { return enabled_; }
  // quick stop (CiA 402 transition 11): every enabled axis brakes with its
  // quick-stop deceleration and stays in Quick stop active, setpoints
  // ignored, until cleared; with set_enabled(false) the axes then go to
  // Switch on disabled. Clearing it (with enabled) resumes Operation
  // enabled from where the rods stand (transition 16).
  void set_quick_stop(bool on) { quick_stop_ = on; }
  bool quick_stop() const { return quick_stop_; }
  // a fault reset (rising edge of controlword bit 7) on one axis, or every
  // faulted axis with −1
  void reset_fault(int axis = -1);

  Phase phase() const { return phase_; }
  const std::string& failure() const { return failure_; }  // why the boot failed
  const Axis& axis(int i) const { return axes_[static_cast<std::size_t>(i)]; }
  const Axis& axis(RodRole rod, AxisKind kind) const { return axis(axis_index(rod, kind)); }
  BusState bus_state() const { return bus_state_; }
  const Stats& stats() const { return stats_; }
  const DrivesConfig& config() const { return config_; }

 private:
  void build_configuration(Axis& a) const;
  void dispatch(const CanFrame& f);
  void advance_boot(double now);
  void send_next_sdo(Axis& a, double now);
  void fail(const std::string& why);
  void update_feedback(Axis& a);
  void command(Axis& a, const AxisSetpoint& sp);
  bool send(const CanFrame& f, double now);  // true when queued

  DrivesConfig config_;
  CanTransport& bus_;
  std::array<Axis, kAxes> axes_;
  std::array<std::int8_t, 128> axis_of_node_{};  // node id → axis index, −1 if none
  Phase phase_ = Phase::Idle;
  std::string failure_;
  bool enabled_ = false;
  bool quick_stop_ = false;
  BusState bus_state_ = BusState::Active;
  double boot_deadline_ = 0;
  double next_heartbeat_ = 0;
  Stats stats_;
};

}  // namespace kicker
