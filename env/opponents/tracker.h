// Tracker: a reactive scripted player for either side, KiRo's simplest idea
// (thesis §2.2): every rod follows the ball's y with its nearest figure
// (preferring the figure it already uses) and, when the ball is just ahead
// and in line, winds up and kicks. No MDP and no atomic actions: it is the
// sparring partner for `kicker sim`, the demo and the benchmarks until the
// opponents of SPEC §7 exist. Works in its team's own frame, so the same
// object can play the robot (fed read()) or the opponent (fed the mirrored
// view).
#pragma once

#include <array>
#include <cstdint>
#include <random>

#include "kicker/env/world/opponent_policy.h"
#include "kicker/env/world/table_config.h"

namespace kicker {

struct TrackerParams {
  double strike_zone = 0.05;   // kick when 0 < dx < strike_zone (m)
  double aim_tolerance = 0.02; // and |figure y − ball y| below this (m)
  double wind_up = -0.9;       // back-swing angle (rad)
  double strike = 1.2;         // follow-through angle (rad)
  double y_error = 0.004;      // σ of the aim error drawn per kick (m)
};

class Tracker final : public OpponentPolicy {
 public:
  Tracker(const TableConfig& table, const TrackerParams& params = {});
  void reset(std::uint64_t seed) override;
  void act(const Observation& view, RodCommands& commands) override;

 private:
  enum class Phase { Ready, WindUp, Strike };
  TableConfig table_;
  TrackerParams p_;
  std::array<Phase, kRodsPerTeam> phase_{};
  std::array<int, kRodsPerTeam> figure_{};
  std::array<double, kRodsPerTeam> aim_{};
  std::mt19937_64 rng_;
};

}  // namespace kicker
