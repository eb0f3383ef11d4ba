// FakeCia402Drive: a CANopen CiA 402 servo drive emulated on any
// CanTransport, the peer the drive master is tested against and what the
// virtual table puts on its bus. It implements NMT (boot-up, start, stop,
// resets), an expedited SDO server over its object dictionary, PDOs by the
// mapping the master configures (synchronous to SYNC), heartbeat produced
// (0x1017) and consumed (0x1016) with the abort-connection action (0x6007),
// the 402 state machine, and a motor that moves in cyclic synchronous or
// profile position within its limits: software limits 0x607D, speed 0x607F
// (and 0x6081 in pp), acceleration 0x60C5 (0x6083 in pp) and the torque the
// current limit 0x6073 allows. Faults and EMCY on demand. Time is the
// transport's clock; call poll() often (every millisecond or so).
//
// External motor mode (the virtual table): the motor is outside the drive
// (a simulated rod). The drive then does not move its motor itself; the
// owner sets the encoder with set_actual() and reads what the drive asks of
// its motor (target(), the limits, power_stage_on()) to move it.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>

#include "kicker/hardware/can/can_transport.h"
#include "kicker/hardware/drives/canopen.h"
#include "kicker/hardware/drives/cia402.h"
#include "kicker/hardware/drives/drive_config.h"
#include "kicker/hardware/drives/object_dictionary.h"
#include "kicker/hardware/drives/trajectory.h"

namespace kicker {

class FakeCia402Drive {
 public:
  struct Params {
    std::uint8_t node_id = 1;
    // counts/s² gained per ampere of motor current (torque constant over the
    // load's inertia, in encoder counts)
    double accel_per_amp = 1e6;
    double motor_max_speed = std::numeric_limits<double>::infinity();  // counts/s
    std::int32_t start_position = 0;  // counts at power-on
    // the highest max current (0x6073, ‰ of rated) the power stage accepts:
    // its peak current; SDO writes above it are aborted (value range)
    std::uint16_t peak_current_permille = 65535;
    double step = 0.001;              // s, motion integration step
    // SYNC watchdog: in csp, Operation enabled, no SYNC for more than this
    // many interpolation periods (0x60C2) → EMCY kEmcySyncLost and the fault
    // reaction (servo drives stop on a lost SYNC); 0 = no watchdog
    double sync_loss_periods = 2.5;
  };
  static constexpr std::uint16_t kEmcySyncLost = 0x8700;  // CiA 301 8xxx: communication (our choice: "SYNC lost")
  // the emulation of a configured axis moving a load of `inertia` (kg for a
  // slide, kg m² for a turn, at the rod)
  static Params params_for(const AxisConfig& axis, double inertia);

  FakeCia402Drive(const Params& params, CanTransport& bus);

  // handles every frame received by now, moves the motor to the clock's
  // time, produces heartbeats and watches the master's. Sends its boot-up
  // message on the first call (power-on).
  void poll();

  // faults on demand: a fault with `error_code` (EMCY sent, state → Fault);
  // a fault reset succeeds only once the condition is cleared
  void raise_fault(std::uint16_t error_code);
  void clear_fault_condition();
  // the hard-wired emergency stop cuts (false) or restores the power stage's
  // voltage: the motor has no torque and the statusword's bit 4 drops,
  // the state machine stays where it is (what the master observes)
  void set_power_stage_voltage(bool on) { voltage_ = on; }
  // heartbeats stop (a node whose heartbeat producer died) or resume
  void set_heartbeat_silent(bool silent) { heartbeat_silent_ = silent; }
  // the SYNC watchdog's window in interpolation periods (0 = off); see Params
  void set_sync_watchdog(double periods) { params_.sync_loss_periods = periods; }
  // a drive that confirms SDO writes of this object but keeps its value (a
  // firmware without the feature); nullopt: none
  void ignore_writes_to(std::optional<canopen::ObjectId> object) { ignored_write_ = object; }
  // power-on reset: object dictionary to defaults, boot-up again
  void power_cycle();

  // external motor mode (default off: the drive moves its own motor)
  void set_external_motion(bool external) { external_ = external; }
  bool external_motion() const { return external_; }
  // external motor: the encoder now (counts) and its speed (counts/s), on
  // the clock's time; the actual current (0x6078) follows from the change
  // of speed since the previous call (0 while the power stage is off)
  void set_actual(double position_counts, double velocity_counts);

  // what the drive asks of its motor now (counts, counts/s, counts/s²)
  // the position followed: csp the latest setpoint (applied at SYNC), pp the
  // target of the last new set-point; clipped to the software limits 0x607D
  double target() const;
  bool profile_position() const;  // 0x6060 = pp (else csp)
  // speed limit: 0x607F and the motor's top speed, in pp also 0x6081
  double speed_limit() const;
  // acceleration limit: 0x60C5, in pp also 0x6083 (the current limit apart)
  double accel_limit() const;
  // the acceleration the max current (0x6073 · 0x6075) allows the load
  double current_accel_limit() const;
  double max_current() const;  // A: 0x6073 · 0x6075
  // Quick stop active brakes with this: 0x6085, at most 0x60C6
  double quick_stop_deceleration() const;
  // the power stage is on: Operation enabled, Quick stop active or Fault
  // reaction active (the motor is driven); otherwise the motor holds
  bool power_stage_on() const;

  // inspection
  canopen::NmtState nmt_state() const { return nmt_; }
  cia402::State state() const { return state_; }
  double position() const { return motion_.position; }   // counts
  double velocity() const { return motion_.velocity; }   // counts/s
  const canopen::ObjectDictionary& objects() const { return od_; }
  std::uint16_t statusword() const;
  int emcy_sent() const { return emcy_sent_; }
  std::uint16_t last_emcy() const { return last_emcy_; }
  int heartbeat_timeouts() const { return heartbeat_timeouts_; }  // master heartbeats missed
  double last_master_heartbeat() const { return master_heartbeat_time_; }  // s, when the last one arrived
  double last_sync() const { return last_sync_; }                          // s, when the last SYNC arrived
  int syncs() const { return syncs_; }
  int sync_losses() const { return sync_losses_; }  // SYNC watchdog faults

  // 0x6085 quick stop deceleration (counts/s²); not in objects.h since the
  // master does not configure it
  static constexpr canopen::ObjectId kQuickStopDeceleration{0x6085, 0, 4};

 private:
  void build_dictionary();
  void boot();
  void handle(const CanFrame& f);
  void handle_nmt(canopen::NmtCommand c);
  void handle_sdo(const CanFrame& f);
  void on_sync(double t);
  void apply_rpdo(int pdo, const CanFrame& f);
  void after_controlword();
  void send_tpdos();
  void move_to(double t);
  void watch_master(double t);
  void watch_sync(double t);
  void produce_heartbeat(double t);
  void send_emcy(std::uint16_t code);
  void publish();  // state, position, velocity, current into the dictionary
  void send(const CanFrame& f);

  Params params_;
  CanTransport& bus_;
  canopen::ObjectDictionary od_;
  bool powered_ = false;
  canopen::NmtState nmt_ = canopen::NmtState::BootUp;
  cia402::State state_ = cia402::State::NotReadyToSwitchOn;
  std::uint16_t last_controlword_ = 0;
  // RPDO data received since the last SYNC (synchronous RPDOs), per PDO
  CanFrame latched_[2]{};
  bool has_latched_[2] = {false, false};
  MotionState motion_{};
  double motion_time_ = 0;
  double accel_now_ = 0;        // counts/s² in the last step
  std::int32_t target_ = 0;     // the position being moved to (counts)
  bool setpoint_ack_ = false;   // pp: statusword bit 12
  bool fault_condition_ = false;
  bool heartbeat_silent_ = false;
  std::optional<canopen::ObjectId> ignored_write_;
  bool voltage_ = true;  // the power stage's supply (the emergency stop)
  double next_heartbeat_ = 0;
  bool master_seen_ = false;
  double master_heartbeat_time_ = 0;
  int syncs_ = 0;
  bool sync_armed_ = false;  // a SYNC seen in Operation enabled (csp)
  double last_sync_ = 0;
  int sync_losses_ = 0;
  int emcy_sent_ = 0;
  std::uint16_t last_emcy_ = 0;
  int heartbeat_timeouts_ = 0;
  bool external_ = false;       // external motor mode
  bool actual_seen_ = false;    // set_actual() was called since power-on
  double actual_time_ = 0;      // s, of the last set_actual()
};

}  // namespace kicker
