#include "kicker/hardware/drives/cia402.h"

namespace kicker::cia402 {

const char* state_name(State s) {
  switch (s) {
    case State::NotReadyToSwitchOn: return "not ready to switch on";
    case State::SwitchOnDisabled: return "switch on disabled";
    case State::ReadyToSwitchOn: return "ready to switch on";
    case State::SwitchedOn: return "switched on";
    case State::OperationEnabled: return "operation enabled";
    case State::QuickStopActive: return "quick stop active";
    case State::FaultReactionActive: return "fault reaction active";
    case State::Fault: return "fault";
    case State::Unknown: return "unknown";
  }
  return "?";
}

State decode_statusword(std::uint16_t sw) {
  switch (sw & 0x4F) {
    case 0x00: return State::NotReadyToSwitchOn;
    case 0x40: return State::SwitchOnDisabled;
    case 0x0F: return State::FaultReactionActive;
    case 0x08: return State::Fault;
    default: break;
  }
  switch (sw & 0x6F) {
    case 0x21: return State::ReadyToSwitchOn;
    case 0x23: return State::SwitchedOn;
    case 0x27: return State::OperationEnabled;
    case 0x07: return State::QuickStopActive;
    default: return State::Unknown;
  }
}

std::uint16_t statusword_bits(State s) {
  switch (s) {
    case State::NotReadyToSwitchOn: return 0x0000;
    case State::SwitchOnDisabled: return 0x0040;
    case State::ReadyToSwitchOn: return 0x0021 | kSwVoltageEnabled;
    case State::SwitchedOn: return 0x0023 | kSwVoltageEnabled;
    case State::OperationEnabled: return 0x0027 | kSwVoltageEnabled;
    case State::QuickStopActive: return 0x0007 | kSwVoltageEnabled;
    case State::FaultReactionActive: return 0x000F | kSwVoltageEnabled;
    case State::Fault: return 0x0008;
    case State::Unknown: return 0x0000;
  }
  return 0;
}

std::uint16_t controlword_towards(State s, bool enable) {
  if (!enable) {
    switch (s) {
      case State::OperationEnabled: return kCwDisableOperation;  // 5: → switched on
      case State::SwitchedOn: return kCwShutdown;                // 6: → ready to switch on
      default: return kCwDisableVoltage;                         // 7, 9, 10, 12: → switch on disabled
    }
  }
  switch (s) {
    case State::SwitchOnDisabled: return kCwShutdown;        // 2
    case State::ReadyToSwitchOn: return kCwSwitchOn;         // 3
    case State::SwitchedOn: return kCwEnableOperation;       // 4
    case State::OperationEnabled: return kCwEnableOperation; // stay
    case State::QuickStopActive: return kCwEnableOperation;  // 16
    default: return kCwDisableVoltage;                       // not ready, fault: wait
  }
}

Command decode_controlword(std::uint16_t cw, std::uint16_t previous) {
  if ((cw & 0x80) && !(previous & 0x80)) return Command::FaultReset;
  if (cw & 0x80) return Command::None;  // bit 7 held high: no command
  if ((cw & 0x02) == 0) return Command::DisableVoltage;   // x x 0 x
  if ((cw & 0x06) == 0x02) return Command::QuickStop;     // x 0 1 x
  if ((cw & 0x07) == 0x06) return Command::Shutdown;      // x 1 1 0
  if ((cw & 0x0F) == 0x07) return Command::SwitchOn;      // 0 1 1 1 (also Disable operation)
  if ((cw & 0x0F) == 0x0F) return Command::EnableOperation;
  return Command::None;
}

State device_transition(State s, Command c) {
  switch (s) {
    case State::SwitchOnDisabled:
      return c == Command::Shutdown ? State::ReadyToSwitchOn : s;  // 2
    case State::ReadyToSwitchOn:
      if (c == Command::SwitchOn || c == Command::EnableOperation) return State::SwitchedOn;    // 3
      if (c == Command::DisableVoltage || c == Command::QuickStop) return State::SwitchOnDisabled;  // 7
      return s;
    case State::SwitchedOn:
      if (c == Command::EnableOperation) return State::OperationEnabled;                        // 4
      if (c == Command::Shutdown) return State::ReadyToSwitchOn;                                 // 6
      if (c == Command::DisableVoltage || c == Command::QuickStop) return State::SwitchOnDisabled;  // 10
      return s;
    case State::OperationEnabled:
      if (c == Command::SwitchOn) return State::SwitchedOn;                // 5 (disable operation)
      if (c == Command::Shutdown) return State::ReadyToSwitchOn;           // 8
      if (c == Command::DisableVoltage) return State::SwitchOnDisabled;    // 9
      if (c == Command::QuickStop) return State::QuickStopActive;          // 11
      return s;
    case State::QuickStopActive:
      if (c == Command::DisableVoltage) return State::SwitchOnDisabled;    // 12
      if (c == Command::EnableOperation) return State::OperationEnabled;   // 16
      return s;
    case State::Fault:
      return c == Command::FaultReset ? State::SwitchOnDisabled : s;       // 15
    default:
      return s;
  }
}

}  // namespace kicker::cia402
