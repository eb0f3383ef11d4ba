// The planning tree's leaf heuristics (thesis §2.2: the leaves that are not
// goals are valued by a heuristic). Two are offered:
//   hand   the thesis-style heuristic on the ball's position and control:
//          ball_x × (ball x / half the field's length) + control × (+1 when
//          the robot controls the ball, −1 when the opponent does)
//   table  a learned table's utilities (the ADP agent's) of the MDP state
//          the leaf reached, so the planner can stand on a pretrained
//          table; the hand heuristic where a leaf reached no MDP state
// Goals are worth +1 and −1 under both.
#pragma once

#include <optional>
#include <vector>

#include "kicker/agents/planning/planner_config.h"
#include "kicker/agents/planning/playout.h"

namespace kicker {

class LeafValue {
 public:
  // `utilities`: one per MDP state (leaf "table"); empty for "hand"
  LeafValue(const PlannerConfig& config, double field_length, std::vector<double> utilities = {});
  double operator()(const PlayoutResult& r) const;
  // a planning state not expanded further
  double of_state(MdpState s, double ball_x, Controller c) const;
  double hand(double ball_x, Controller c) const;
  bool uses_table() const { return !utilities_.empty(); }

 private:
  PlannerConfig::Hand hand_;
  double half_length_;
  std::vector<double> utilities_;
};

}  // namespace kicker
