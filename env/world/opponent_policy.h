// OpponentPolicy: the hook through which the opponent's four rods are played.
// The policy sees what a human at the other side sees (the ball and the
// robot's rods), already mirrored into the opponent's own frame (x → −x,
// y → −y), so it can reuse the robot's own geometry and actions. Scripted
// opponents (Clear, Centered, Blocked, Dynamic) live in env/opponents.
#pragma once

#include <cstdint>
#include <memory>

#include "kicker/env/world/observation.h"
#include "kicker/env/world/rod_command.h"

namespace kicker {

class OpponentPolicy {
 public:
  virtual ~OpponentPolicy() = default;
  // start of an episode; the policy's own randomness comes from `seed`
  virtual void reset(std::uint64_t seed) = 0;
  // view.rods: the opponent's own rods; view.opponent_rods: the robot's rods
  virtual void act(const Observation& view, RodCommands& commands) = 0;
};

// the trivial default: rods held still and centred, figures hanging down
class HoldCentered final : public OpponentPolicy {
 public:
  void reset(std::uint64_t) override {}
  void act(const Observation&, RodCommands& commands) override {
    for (RodCommand& c : commands) c = RodCommand{};
  }
};

}  // namespace kicker
