#include "kicker/hardware/virtual_table/referee.h"

#include <cmath>

#include "kicker/hardware/virtual_table/virtual_table.h"

namespace kicker {

Referee::Referee(const MdpEnvConfig& env, double serve_delay, double startup_seconds)
    : serve_(env.serve),
      stall_seconds_(env.stall_seconds),
      serve_delay_(serve_delay),
      startup_seconds_(startup_seconds),
      world_(env.sim.table, env.world) {}

void Referee::reset(std::uint64_t seed, SimTable& sim) {
  rng_.seed(seed);
  world_.reset();
  in_play_ = false;
  next_serve_ = sim.time() + startup_seconds_;
  sim.place_ball(out_of_view());
}

void Referee::serve(SimTable& sim, VirtualTableStats& stats) {
  serve_ball(serve_, rng_, sim);
  ++stats.serves;
  in_play_ = true;
  last_progress_ = sim.time();
}

void Referee::after_period(SimTable& sim, VirtualTableStats& stats) {
  const double t = sim.time();
  // half a period of slack: times are sums of periods
  const double slack = 0.5 * sim.config().control_period;
  if (!in_play_) {
    if (t + slack >= next_serve_) serve(sim, stats);
    else sim.place_ball(out_of_view());
    return;
  }
  if (sim.goal() != GoalEvent::None) {
    if (sim.goal() == GoalEvent::RobotScored) ++stats.goals_for;
    else ++stats.goals_against;
    in_play_ = false;
    next_serve_ = t + serve_delay_;
    if (serve_delay_ <= 0) serve(sim, stats);
    else sim.place_ball(out_of_view());  // clears the goal event
    return;
  }
  const BallState b = sim.ball();
  Observation truth;
  truth.time = t;
  truth.ball = Vec2{b.position.x, b.position.y};
  truth.ball_time = t;
  truth.rods = sim.rods(Team::Robot);
  world_.update(truth);
  const bool robots = world_.situation().controller == Controller::Robot;
  if (robots || std::hypot(b.velocity.x, b.velocity.y) >= sim.table().speed_classes.still) last_progress_ = t;
  if (sim.ball_out_of_play() || t - last_progress_ > stall_seconds_) {
    ++stats.stalls;
    serve(sim, stats);
  }
}

}  // namespace kicker
