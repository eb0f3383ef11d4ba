// The CiA 402 drive state machine ("power drive system" FSA): statusword
// decoding, the controlword commands, the master's sequencing towards
// Operation enabled, and the device's transitions (used by FakeCia402Drive).
#pragma once

#include <cstdint>

namespace kicker::cia402 {

enum class State {
  NotReadyToSwitchOn,
  SwitchOnDisabled,
  ReadyToSwitchOn,
  SwitchedOn,
  OperationEnabled,
  QuickStopActive,
  FaultReactionActive,
  Fault,
  Unknown,  // a statusword that matches no pattern
};
const char* state_name(State s);

// statusword bits 0–6 (CiA 402 table 30): mask 0x4F or 0x6F, as the state needs
State decode_statusword(std::uint16_t statusword);
// the statusword a device in `s` reports (bits 0–6; bit 4 voltage enabled
// when powered; bit 9 remote is added by the device)
std::uint16_t statusword_bits(State s);

// statusword bits beyond the state
inline constexpr std::uint16_t kSwVoltageEnabled = 1u << 4;
inline constexpr std::uint16_t kSwWarning = 1u << 7;
inline constexpr std::uint16_t kSwRemote = 1u << 9;
inline constexpr std::uint16_t kSwTargetReached = 1u << 10;
inline constexpr std::uint16_t kSwSetPointAcknowledge = 1u << 12;  // pp: set-point taken; csp: following

// controlword commands (CiA 402 table 28); bit 7 fault reset acts on its rising edge
inline constexpr std::uint16_t kCwShutdown = 0x0006;
inline constexpr std::uint16_t kCwSwitchOn = 0x0007;
inline constexpr std::uint16_t kCwEnableOperation = 0x000F;
inline constexpr std::uint16_t kCwDisableVoltage = 0x0000;
inline constexpr std::uint16_t kCwQuickStop = 0x0002;
inline constexpr std::uint16_t kCwDisableOperation = 0x0007;
inline constexpr std::uint16_t kCwFaultReset = 0x0080;
// operation-mode bits (profile position)
inline constexpr std::uint16_t kCwNewSetPoint = 1u << 4;
inline constexpr std::uint16_t kCwChangeSetImmediately = 1u << 5;
inline constexpr std::uint16_t kCwHalt = 1u << 8;

// the command a master sends a device in `s` to move it one step towards
// Operation enabled (enable) or Switch on disabled (!enable). In Fault it is
// Disable voltage: leaving Fault needs a fault reset (an edge of bit 7),
// which the caller asks for on purpose.
std::uint16_t controlword_towards(State s, bool enable);

// what the controlword asks for, by CiA 402's bit patterns
enum class Command { None, Shutdown, SwitchOn, EnableOperation, DisableVoltage, QuickStop, DisableOperation, FaultReset };
Command decode_controlword(std::uint16_t controlword, std::uint16_t previous);
// the device's state after `command` in state `s` (transitions 2–12, 15, 16);
// faults (13, 14) and the automatic 0–1 are the device's own events
State device_transition(State s, Command command);

}  // namespace kicker::cia402
