// The CiA 402 state machine: every statusword pattern → state (don't-care
// bits ignored), the controlword commands, the master's sequence from Switch
// on disabled to Operation enabled, the device transitions, and fault reset.
#include "kicker/hardware/drives/cia402.h"

#include <gtest/gtest.h>

#include <random>

namespace kicker::cia402 {
namespace {

struct Pattern {
  std::uint16_t bits;  // the state bits
  std::uint16_t mask;  // bits that decide
  State state;
};

// CiA 402 table 30 (statusword bits 6, 5, 3, 2, 1, 0)
const Pattern kPatterns[] = {
    {0x0000, 0x4F, State::NotReadyToSwitchOn},  {0x0040, 0x4F, State::SwitchOnDisabled},
    {0x0021, 0x6F, State::ReadyToSwitchOn},     {0x0023, 0x6F, State::SwitchedOn},
    {0x0027, 0x6F, State::OperationEnabled},    {0x0007, 0x6F, State::QuickStopActive},
    {0x000F, 0x4F, State::FaultReactionActive}, {0x0008, 0x4F, State::Fault},
};

TEST(Cia402Statusword, EveryPatternDecodesToItsState) {
  for (const Pattern& p : kPatterns) EXPECT_EQ(decode_statusword(p.bits), p.state) << std::hex << p.bits;
}

TEST(Cia402Statusword, DontCareBitsDoNotChangeTheState) {
  std::mt19937 rng(1);
  for (const Pattern& p : kPatterns) {
    for (int i = 0; i < 200; ++i) {
      const auto noise = static_cast<std::uint16_t>(rng() & ~p.mask & 0xFFFF);
      EXPECT_EQ(decode_statusword(static_cast<std::uint16_t>(p.bits | noise)), p.state)
          << state_name(p.state) << " with 0x" << std::hex << (p.bits | noise);
    }
  }
}

TEST(Cia402Statusword, PatternsOutsideTheTableAreUnknown) {
  EXPECT_EQ(decode_statusword(0x0001), State::Unknown);  // ready to switch on without bit 5
  EXPECT_EQ(decode_statusword(0x0003), State::Unknown);
  EXPECT_EQ(decode_statusword(0x0041), State::Unknown);  // switch on disabled with bit 0
  EXPECT_EQ(decode_statusword(0x0029), State::Unknown);  // fault bit with ready bits, not 0x0F
}

TEST(Cia402Statusword, DeviceBitsDecodeBackToTheirState) {
  for (const Pattern& p : kPatterns) EXPECT_EQ(decode_statusword(statusword_bits(p.state) | kSwRemote), p.state);
}

TEST(Cia402Controlword, CommandsByBitPattern) {
  EXPECT_EQ(decode_controlword(0x0006, 0), Command::Shutdown);
  EXPECT_EQ(decode_controlword(0x000E, 0), Command::Shutdown);  // bit 3 does not matter
  EXPECT_EQ(decode_controlword(0x0007, 0), Command::SwitchOn);
  EXPECT_EQ(decode_controlword(0x000F, 0), Command::EnableOperation);
  EXPECT_EQ(decode_controlword(0x0000, 0), Command::DisableVoltage);
  EXPECT_EQ(decode_controlword(0x000D, 0), Command::DisableVoltage);  // bit 1 low
  EXPECT_EQ(decode_controlword(0x0002, 0), Command::QuickStop);
  EXPECT_EQ(decode_controlword(0x000B, 0), Command::QuickStop);
  EXPECT_EQ(decode_controlword(0x001F, 0x000F), Command::EnableOperation);  // mode bits do not matter
}

TEST(Cia402Controlword, FaultResetIsTheRisingEdgeOfBitSeven) {
  EXPECT_EQ(decode_controlword(0x0080, 0x0000), Command::FaultReset);
  EXPECT_EQ(decode_controlword(0x0080, 0x0080), Command::None);  // held high: nothing new
  EXPECT_EQ(decode_controlword(0x0086, 0x0006), Command::FaultReset);
}

TEST(Cia402Sequence, MasterBringsADriveFromSwitchOnDisabledToOperationEnabled) {
  State s = State::SwitchOnDisabled;
  std::uint16_t prev = 0;
  const std::uint16_t expected_cw[] = {kCwShutdown, kCwSwitchOn, kCwEnableOperation};
  const State expected_state[] = {State::ReadyToSwitchOn, State::SwitchedOn, State::OperationEnabled};
  for (int step = 0; step < 3; ++step) {
    const std::uint16_t cw = controlword_towards(s, true);
    EXPECT_EQ(cw, expected_cw[step]) << "step " << step;
    s = device_transition(s, decode_controlword(cw, prev));
    prev = cw;
    EXPECT_EQ(s, expected_state[step]) << "step " << step;
  }
  EXPECT_EQ(controlword_towards(s, true), kCwEnableOperation);  // stays
}

TEST(Cia402Sequence, MasterBringsADriveBackToSwitchOnDisabled) {
  State s = State::OperationEnabled;
  std::uint16_t prev = kCwEnableOperation;
  const State expected[] = {State::SwitchedOn, State::ReadyToSwitchOn, State::SwitchOnDisabled};
  for (State want : expected) {
    const std::uint16_t cw = controlword_towards(s, false);
    s = device_transition(s, decode_controlword(cw, prev));
    prev = cw;
    EXPECT_EQ(s, want);
  }
}

TEST(Cia402Sequence, FaultNeedsAResetEdgeAndThenTheEnableSequence) {
  State s = State::Fault;
  EXPECT_EQ(controlword_towards(s, true), kCwDisableVoltage);  // the master waits for a reset request
  EXPECT_EQ(device_transition(s, decode_controlword(kCwEnableOperation, 0)), State::Fault);
  s = device_transition(s, decode_controlword(kCwFaultReset, kCwDisableVoltage));
  EXPECT_EQ(s, State::SwitchOnDisabled);  // transition 15
  EXPECT_EQ(controlword_towards(s, true), kCwShutdown);
}

TEST(Cia402Device, TransitionTable) {
  struct Row {
    State from;
    Command command;
    State to;
    int number;  // CiA 402 transition
  };
  const Row rows[] = {
      {State::SwitchOnDisabled, Command::Shutdown, State::ReadyToSwitchOn, 2},
      {State::ReadyToSwitchOn, Command::SwitchOn, State::SwitchedOn, 3},
      {State::SwitchedOn, Command::EnableOperation, State::OperationEnabled, 4},
      {State::OperationEnabled, Command::DisableOperation, State::OperationEnabled, 0},  // decodes as SwitchOn
      {State::OperationEnabled, Command::SwitchOn, State::SwitchedOn, 5},
      {State::SwitchedOn, Command::Shutdown, State::ReadyToSwitchOn, 6},
      {State::ReadyToSwitchOn, Command::DisableVoltage, State::SwitchOnDisabled, 7},
      {State::ReadyToSwitchOn, Command::QuickStop, State::SwitchOnDisabled, 7},
      {State::OperationEnabled, Command::Shutdown, State::ReadyToSwitchOn, 8},
      {State::OperationEnabled, Command::DisableVoltage, State::SwitchOnDisabled, 9},
      {State::SwitchedOn, Command::DisableVoltage, State::SwitchOnDisabled, 10},
      {State::SwitchedOn, Command::QuickStop, State::SwitchOnDisabled, 10},
      {State::OperationEnabled, Command::QuickStop, State::QuickStopActive, 11},
      {State::QuickStopActive, Command::DisableVoltage, State::SwitchOnDisabled, 12},
      {State::Fault, Command::FaultReset, State::SwitchOnDisabled, 15},
      {State::QuickStopActive, Command::EnableOperation, State::OperationEnabled, 16},
      // commands that do not apply leave the state alone
      {State::SwitchOnDisabled, Command::EnableOperation, State::SwitchOnDisabled, 0},
      {State::SwitchOnDisabled, Command::SwitchOn, State::SwitchOnDisabled, 0},
      {State::Fault, Command::Shutdown, State::Fault, 0},
  };
  for (const Row& r : rows)
    EXPECT_EQ(device_transition(r.from, r.command), r.to)
        << "transition " << r.number << " from " << state_name(r.from);
}

}  // namespace
}  // namespace kicker::cia402
