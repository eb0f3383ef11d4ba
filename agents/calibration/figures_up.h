// The simulated table of the fit's reference runs (the free roll, the wall
// bounce): both teams' figures turned up, out of the ball's way.
#pragma once

#include <memory>
#include <numbers>

#include "kicker/env/sim/sim_table.h"

namespace kicker {

// a policy that holds every rod centred with its figures up
class HoldFiguresUp final : public OpponentPolicy {
 public:
  void reset(std::uint64_t) override {}
  void act(const Observation&, RodCommands& commands) override {
    for (RodCommand& c : commands) c = RodCommand{0, 0.5 * std::numbers::pi};
  }
};

// `sim` reset with every figure up and the opponent holding them there;
// the robot's commands to keep them up are `up`
inline RodCommands lift_figures(SimTable& sim) {
  sim.set_opponent(std::make_shared<HoldFiguresUp>());
  sim.reset(0);
  const double up = 0.5 * std::numbers::pi;
  for (Team team : {Team::Robot, Team::Opponent})
    for (int i = 0; i < kRodsPerTeam; ++i) sim.place_rod(team, static_cast<RodRole>(i), 0, up);
  RodCommands commands{};
  for (RodCommand& c : commands) c = RodCommand{0, up};
  return commands;
}

}  // namespace kicker
