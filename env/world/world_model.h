// WorldModel: what the robot believes about the table, updated once per
// 20 ms cycle from an Observation (SPEC §3). It filters the ball
// (BallFilter), keeps the robot's own rods from the encoders, and derives
// the discrete facts that action control and action selection read: who
// controls the ball, which band and y-region it is in relative to that
// rod, its speed class, whether it is locked under a figure, and which
// figure of each rod is the one to act. Every discrete fact has hysteresis
// so that 3 mm of camera noise does not make a still ball flicker between
// states (the thesis's first KiRo lesson, §2.2).
//
// It uses only what the robot senses (camera ball, own encoders), never
// simulator truth; the same code runs on the real table.
#pragma once

#include <array>
#include <filesystem>
#include <optional>

#include "kicker/env/world/ball_filter.h"
#include "kicker/env/world/geometry.h"
#include "kicker/env/world/observation.h"
#include "kicker/env/world/table_config.h"

namespace kicker {

struct WorldModelConfig {
  BallFilterConfig filter;
  // hysteresis: a discrete fact changes only when the value is this far
  // past the boundary (m, m, and a fraction of the speed-class bound)
  double band_margin = 0.004;
  double region_margin = 0.005;
  double speed_margin = 0.3;
  int still_cycles = 3;   // speed below "still" for this many cycles → still
  // locked: a still ball in a lock band under a figure tilted towards it
  double lock_angle_min = 0.3;   // |rod angle| at least this (rad), towards the ball
  double lock_y_tolerance = 0.02; // |figure y − ball y| at most this (m)
  // a rod controls a ball only if one of its figures can get within this
  // (m) of the ball's y (the goalkeeper cannot reach a ball by the wall)
  double reach_margin = 0.02;
  // a goal, as the referee has it: the whole ball behind a goal line, inside
  // the mouth. Seen there (where the camera saw it, goal_margin (m) further
  // for its noise), or estimated there after the camera has lost it for at
  // least goal_unseen (s). The camera sees the ball while part of it is over
  // the field, so a ball entering a goal vanishes; one that hits a post or
  // rests half in the mouth stays in view and is no goal.
  double goal_margin = 0.01;
  double goal_unseen = 0.05;

  static WorldModelConfig load(const std::filesystem::path& file);
  static WorldModelConfig read(const JsonConfig::Node& node);
};

enum class Controller { Nobody, Robot, Opponent };
const char* controller_name(Controller c);

// the discrete situation of one cycle: the input of the MDP state
// classifier (env/mdp) and of the transient rules
struct Situation {
  bool ball_known = false;
  std::optional<Team> goal_for;        // a goal was scored for this team
  Controller controller = Controller::Nobody;
  RodRole rod = RodRole::Goalkeeper;   // controlling rod, in its team's frame
  Band band = Band::None;              // robot rod only: band of the ball
  Region region = Region::Middle;      // robot rod only: y-region (Fig. 5.3)
  SpeedClass speed = SpeedClass::Fast; // with hysteresis
  bool locked = false;                 // pressed under a robot figure
};

class WorldModel {
 public:
  WorldModel(const TableConfig& table, const WorldModelConfig& config);

  void reset();
  // one cycle: feed the camera frame, read the encoders, derive the facts
  void update(const Observation& obs);

  const TableConfig& table() const { return table_; }
  const WorldModelConfig& config() const { return config_; }
  double time() const { return time_; }             // s, of the last observation
  const BallFilter& filter() const { return filter_; }
  bool ball_known() const { return filter_.valid(); }
  // the ball now (the filter's estimate predicted over the camera latency)
  Vec2 ball() const { return ball_; }
  Vec2 ball_velocity() const { return filter_.velocity(); }
  double ball_speed() const { return filter_.speed(); }
  // the ball predicted `dt` seconds after time()
  Vec2 ball_in(double dt) const;
  // seconds after time() until the ball crosses x = c (world frame)
  std::optional<double> time_to_x(double c) const;

  const RodStates& rods() const { return rods_; }
  const RodState& rod(RodRole r) const { return rods_[static_cast<int>(r)]; }
  // x of a robot rod's axis (world frame)
  double rod_x(RodRole r) const { return rod_x_[static_cast<int>(r)]; }
  // ball x − rod x for a robot rod (positive = ahead of the rod)
  double dx(RodRole r) const { return ball_.x - rod_x(r); }
  // band and y-region of the ball relative to each robot rod, with hysteresis
  Band band(RodRole r) const { return bands_[static_cast<int>(r)]; }
  Region region(RodRole r) const { return regions_[static_cast<int>(r)]; }
  // the figure of each robot rod that acts on the ball: the one that can
  // reach the ball's y, keeping the previous choice while it still can
  int figure(RodRole r) const { return figures_[static_cast<int>(r)]; }
  // y of a figure of a robot rod at the rod's current slide
  double figure_y(RodRole r, int figure) const;

  const Situation& situation() const { return situation_; }
  // cycles the ball has been still (speed class Still)
  int still_for() const { return still_count_; }

 private:
  void classify();
  // a figure of the rod can reach y (team frame) to within reach_margin
  bool reaches(RodRole r, double y) const;
  Band band_with_hysteresis(Band previous, double dx) const;
  Region region_with_hysteresis(RodRole r, Region previous, double y) const;
  SpeedClass speed_with_hysteresis(double speed);

  TableConfig table_;
  WorldModelConfig config_;
  BallFilter filter_;
  double time_ = 0;
  Vec2 ball_{};
  RodStates rods_{};
  std::array<double, kRodsPerTeam> rod_x_{};
  std::array<Band, kRodsPerTeam> bands_{};
  std::array<Region, kRodsPerTeam> regions_{};
  std::array<double, kRodsPerTeam> opponent_rod_x_{};
  std::array<int, kRodsPerTeam> figures_{};
  Situation situation_{};
  SpeedClass speed_ = SpeedClass::Fast;
  int still_count_ = 0;
};

}  // namespace kicker
