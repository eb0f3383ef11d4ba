// Ball placements: the ball (and one robot rod) put by hand where a chosen
// MDP start state begins — what a simulator can do and the real table
// never could (thesis §8.2: learn the modules in isolation). MdpEnv's
// reset(seed, placement) starts an episode from one instead of a serve;
// `kicker train --sweep` (agents/training/sweep.h) places the ball in every
// start state in turn.
//
//   target kind                      the ball                                the robot rod
//   {Rod}{Region}Negative/PositiveLock  still, in that lock band             its figure over the ball,
//                                                                            tilted towards it (locked)
//   ...Negative/PositiveLockStill    still, in that lock band                vertical, figures away from the ball
//   ...KickableStill, Still{..}      still, in the kick-able band            vertical, figures away from the ball
//   LowSpeed{Rod}{Region}            rolling slowly along the rod in the     vertical, figures away from the ball
//                                    kick-able band
//   Rolling{Rod}{Region}             rolling slowly across the rod into a    vertical, figures away from the ball
//                                    lock band, from just outside it
//   OpponentDefender, ...            still in front of that opponent rod     (as at reset)
//                                    (goalkeeper or defender for
//                                    OpponentDefender), where its figures reach
//
// y is drawn uniformly from the state's y-region intersected with the
// figures' reach, both narrowed by y_margin; which side of the rod (lock
// bands: the state's; kick-able and Rolling: either) from the same rng.
// The Player watches a ball placed at rest at a robot rod for
// watch_cycles control cycles before it plays (the ball is then still, not
// a slow ball settling); a rolling ball, or one given to the opponent, is
// played at once. KickStart placements ask the Player to classify the first state as a
// KickStart state (Player::start_in): a still or slow ball in the
// kick-able band is then a DribbleKick decision, as after a dribble.
// Every length is in m, every speed in m/s, angles in rad.
#pragma once

#include <array>
#include <optional>
#include <random>
#include <string>

#include "kicker/env/mdp/mdp_state.h"
#include "kicker/env/sim/sim_table.h"
#include "kicker/env/world/json_config.h"

namespace kicker {

struct BallPlacementConfig {
  double y_margin = 0.012;          // inside the region's bounds and the figures' reach
  double lock_dx = 0.045;           // |ball x − rod x| in a lock band
  double kickable_dx = 0.028;       // |ball x − rod x| in the kick-able band (clear of a vertical foot)
  double locked_angle = 1.0;        // the rod's tilt towards a locked ball
  double figure_clearance = 0.05;   // unlocked: every figure at least this far along y from the ball (as the travel allows)
  double approach_gap = 0.006;      // Rolling: starts this far outside the lock band
  std::array<double, 2> low_speed{0.06, 0.15};      // LowSpeed, along the rod
  std::array<double, 2> rolling_speed{0.10, 0.20};  // Rolling, across the rod
  double opponent_dx = 0.045;       // in front of the opponent rod (towards the robot's goal)
  int watch_cycles = 16;            // a ball at rest at a robot rod: BallPlacement::watch_cycles

  // validated against the table's bands and speed classes (errors name the key)
  static BallPlacementConfig read(const JsonConfig::Node& node, const TableConfig& table);
};

struct BallPlacement {
  MdpState target;                    // the start state this placement is for
  std::optional<StateSet> start_in;   // the set the Player classifies the first state in (KickStart)
  Vec3 position, velocity, angular_velocity;  // the ball, world frame (rolling without slip)
  struct RodPose {
    RodRole rod = RodRole::Goalkeeper;
    double slide = 0, angle = 0;
  };
  std::optional<RodPose> rod;         // a robot rod placed at rest
  RodRole opponent_rod = RodRole::Goalkeeper;  // Opponent targets: the rod given the ball
  // control cycles the Player only watches the placed ball (Player::watch),
  // the robot's rods held where they are, before play starts
  int watch_cycles = 0;
};

// a placement for `target` with every random choice from `rng`; nullopt
// (and `why`, if given) for a state no placement starts: a goal state, or
// a region its rod's figures do not reach
std::optional<BallPlacement> place_ball_for(MdpState target, const TableConfig& table, const BallPlacementConfig& c,
                                            std::mt19937_64& rng, std::string* why = nullptr);

// puts the placement on the table (the ball, the rod)
void apply_placement(const BallPlacement& p, SimTable& sim);

}  // namespace kicker
