// Referee: the rules of play on the virtual table, MdpEnv's (env/gym/
// mdp_env.cc): after reset the ball is kept out of the camera's view for
// startup_seconds, then served (serve_ball, MdpEnv's serve distribution); a
// goal is counted for or against the robot, the ball leaves the table and
// is served again after serve_delay; a ball at rest (below the table's
// "still" speed) that the robot does not control for stall_seconds, or out
// of play, is served again. Whether the robot controls the ball is judged
// as MdpEnv judges it, by a WorldModel — here fed with the true ball and
// rods, since the runner's own world model is not visible from the table.
#pragma once

#include <cstdint>
#include <random>

#include "kicker/env/gym/mdp_env.h"
#include "kicker/env/sim/sim_table.h"
#include "kicker/env/world/world_model.h"

namespace kicker {

struct VirtualTableStats;

class Referee {
 public:
  Referee(const MdpEnvConfig& env, double serve_delay, double startup_seconds);

  // a new game on `sim` (already reset): the ball out of view until the
  // first serve, startup_seconds from now
  void reset(std::uint64_t seed, SimTable& sim);
  // after every control period: serves, goals, stalls
  void after_period(SimTable& sim, VirtualTableStats& stats);

  bool ball_in_play() const { return in_play_; }
  double next_serve_time() const { return next_serve_; }  // s of sim time, while not in play

  // where a ball out of the game is kept: far above the table, out of the
  // camera's view (held there every period)
  static Vec3 out_of_view() { return {0, 0, 10.0}; }

 private:
  void serve(SimTable& sim, VirtualTableStats& stats);

  MdpEnvConfig::Serve serve_;
  double stall_seconds_;
  double serve_delay_, startup_seconds_;
  std::mt19937_64 rng_;
  bool in_play_ = false;
  double next_serve_ = 0;
  double last_progress_ = 0;
  WorldModel world_;  // who controls the ball, from the truth
};

}  // namespace kicker
