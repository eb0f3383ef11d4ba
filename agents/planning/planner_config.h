// PlannerConfig: the planning tree's numbers (configs/planner.json): how
// deep and wide the tree grows, how long a playout runs before the leaf
// heuristic values it, the reaction hypotheses and their counting prior,
// the leaf heuristic, the deadline, worker threads, and the planning
// simulator's mismatch with the table it plays (model error).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "kicker/env/world/json_config.h"

namespace kicker {

inline constexpr int kMaxPlanningDepth = 4;
inline constexpr int kMaxPlanningReactions = 64;
inline constexpr int kMaxPlanningSamples = 64;

enum class LeafHeuristic { Hand, Table };
const char* leaf_heuristic_name(LeafHeuristic h);  // "hand", "table"

struct PlannerConfig {
  int depth = 2;  // layers of robot decisions (1: the root's actions only)
  // per layer (index 0: the root): at most this many of the robot's
  // actions and of the most probable reactions are branched on
  std::vector<int> actions_per_layer{6, 2, 2, 1};
  std::vector<int> reactions_per_layer{3, 1, 1, 1};
  // playouts of each (action, reaction) pair, each with its own seed (the
  // actions of a node meet the same seeds): the play is noisy (camera,
  // opponent), and one playout a pair lets the maximum over actions pick
  // the luckiest
  std::vector<int> samples_per_layer{1, 1, 1, 1};
  double horizon = 0.5;     // s of play after which a playout ends in a leaf
  int watch_cycles = 3;     // a playout's Player watches the placed ball this long (rods held)
  int settle_cycles = 10;   // then plays at most this long to reach the decision
  // at the root, before the Player watches, the reaction hypothesis plays
  // this long with the ball held where the robot estimates it (the robot's
  // rods held), and the root starts again with the opponent's rods, which
  // the robot cannot see, where that hypothesis put them; 0: they start
  // centred
  int opponent_settle_cycles = 0;
  // reaction hypotheses: opponent policies by name ("hold": rods still and
  // centred; otherwise env/opponents' registry, e.g. tracker, clear); in
  // the file a comma-separated list
  std::vector<std::string> reactions{"hold", "tracker", "clear"};
  double prior_count = 1;   // counts each hypothesis starts with, per situation
  double gamma = 0.95;      // discount per layer
  double step_reward = -0.001;
  struct Hand {
    double ball_x = 0.3;    // value of the ball at the opponent's goal line (linear in x)
    double control = 0.2;   // robot controls +, opponent controls −
  } hand;
  LeafHeuristic leaf = LeafHeuristic::Hand;
  std::filesystem::path table;  // leaf "table": the table file (kicker train)
  // the MdpEnv config whose simulator the planner plays out on where the
  // command has none of its own (kicker run, kicker virtual-table)
  std::filesystem::path simulator;
  // wall-clock budget of a decision (s): iterative deepening, the deepest
  // complete layer decides; 0: always the full depth (reproducible)
  double deadline = 0;
  int threads = 1;           // playout workers
  double model_error = 0;    // the planning simulator's mismatch (model_error.h)
  std::uint64_t seed = 7;    // the playouts' randomness

  static PlannerConfig load(const std::filesystem::path& file);
  static PlannerConfig read(const JsonConfig::Node& node);
};

}  // namespace kicker
