// SafetySupervisor: what stands between the Player and the drives.
// Every cycle it takes the Player's four RodCommands (or none, when the
// Player produced nothing fresh) and what the hardware reports, and decides
// what the drives are sent:
//   - every command clamped to the axis's travel, speed, acceleration and
//     force/torque limits (DrivesConfig, from table.json); a command that is
//     not finite is not a command;
//   - no fresh command for command_timeout_cycles → hold the rods where they
//     are; hold_cycles more → quick stop;
//   - camera stale, or the ball not seen, for more than camera_stale → the
//     ball is unknown and the rods go to the safe pose, slowly; play resumes
//     when the camera sees the ball again;
//   - bus-off, frames refused by the transport for transmit_fail_cycles
//     cycles in a row (a full transmit queue), a lost heartbeat, a drive
//     fault, or the emergency stop (hard-wired; only observed, as the
//     drives losing their voltage) → quick stop, and after stop_seconds the
//     drives are disabled.
// A quick stop or a disabled state is left only by recover() (an operator's
// decision), and only once the cause is gone. Pure logic: no I/O, no clock
// of its own, no allocation; the runner and the tests drive it.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "kicker/env/world/observation.h"
#include "kicker/env/world/rod_command.h"
#include "kicker/hardware/can/can_frame.h"
#include "kicker/hardware/drives/drive_config.h"
#include "kicker/hardware/drives/drive_master.h"
#include "kicker/hardware/runner/runner_config.h"

namespace kicker {

enum class SafetyState {
  Active,     // the Player's commands, clamped
  SafePose,   // camera stale or ball lost: rods to the safe pose
  Holding,    // no fresh command: rods held where they are
  QuickStop,  // braking: the drives' quick stop
  Disabled,   // drives disabled; waits for recover()
};
const char* safety_state_name(SafetyState s);

// why the supervisor left Active (logged once, when it happens)
enum class SafetyCause {
  None, CommandTimeout, CameraStale, BallLost, BusOff, TransmitFailed, HeartbeatLost, DriveFault, EmergencyStop, Recovered,
};
const char* safety_cause_name(SafetyCause c);

// what the hardware reports this cycle
struct SafetyInputs {
  double time = 0;                    // s, the runner's clock
  std::optional<double> last_frame;   // s, when the newest camera frame arrived (none yet: nullopt)
  std::optional<double> last_ball;    // s, when the newest frame showing the ball arrived
  BusState bus = BusState::Active;
  std::array<AxisHealth, kAxes> health{};  // by axis_index
  bool emergency_stop = false;        // observed: the drives' power stage lost its voltage
  bool transmit_failed = false;       // frames were refused by the CAN transport since the last cycle
  RodStates rods{};                   // measured, by RodRole
};

// what the drives are sent this cycle
struct SafetyDecision {
  RodCommands commands{};   // clamped, by RodRole
  bool enable = true;       // DriveMaster::set_enabled
  bool quick_stop = false;  // DriveMaster::set_quick_stop
  bool ball_unknown = false;  // the Player is told the camera sees nothing
  SafetyState state = SafetyState::Active;
  SafetyCause cause = SafetyCause::None;  // set in the cycle the state changed
};

// the emergency stop as the drives show it: a drive in a powered state
// (Ready to switch on … Quick stop active) whose statusword says its
// voltage is gone (bit 4): the hard-wired stop cut the power stage
bool voltage_lost(const AxisFeedback& f);

class SafetySupervisor {
 public:
  SafetySupervisor(const SafetyConfig& config, const DrivesConfig& drives);

  // one cycle: `wanted` is the Player's commands, or nullptr when it
  // produced none this cycle
  SafetyDecision supervise(const RodCommands* wanted, const SafetyInputs& in);
  // the operator's recovery from QuickStop or Disabled: granted (true) when
  // the bus is active, every axis is free of faults and lost heartbeats, and
  // the emergency stop is released (the inputs of the last supervise())
  bool recover();

  SafetyState state() const { return state_; }
  SafetyCause last_cause() const { return last_cause_; }
  // the command clamped to the limits of `rod` (not finite → nullopt)
  std::optional<RodCommand> clamp(RodRole rod, const RodCommand& c) const;
  const SafetyConfig& config() const { return config_; }

 private:
  SafetyCause hard_fault(const SafetyInputs& in) const;  // uses refused_
  RodCommands hold_at(const RodStates& rods) const;
  RodCommands safe_pose() const;
  void enter(SafetyState s, SafetyCause cause, double t, SafetyDecision& d);

  SafetyConfig config_;
  DrivesConfig drives_;
  SafetyState state_ = SafetyState::Active;
  SafetyCause last_cause_ = SafetyCause::None;
  int missed_ = 0;            // consecutive cycles without a fresh command
  int refused_ = 0;           // consecutive cycles with refused frames
  RodCommands last_{};        // the last clamped command
  bool have_last_ = false;
  RodCommands held_{};        // Holding: where the rods were held
  double stop_since_ = 0;     // QuickStop: when it began
  SafetyInputs last_in_{};
};

}  // namespace kicker
