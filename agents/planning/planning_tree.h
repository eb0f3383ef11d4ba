// PlanningTree: Tacke's decision-theoretic planning (thesis §2.2, Fig. 2.8)
// as a Selector. At a decision point, where the robot controls the ball,
// the tree branches on the robot's actions, then on the opponent's reaction
// hypotheses (probabilities learned by counting, ReactionCounts; taken as
// independent of the robot's action, which is done within half a second),
// and plays every (action, reaction) pair out on a restored copy of the
// planning simulator until the next planning state (playout.h). Layers
// repeat to `depth`; leaves that are not goals are valued by the leaf
// heuristic (leaf_value.h), and the tree is backed up as an expectimax:
//   V(node) = max_a Σ_h P(h | situation) Q(a, h),   Q(a, h) the mean of the pair's playouts:
//   Q(a, h) = step_reward + gamma V(child)   the playout reached a planning state that is expanded
//           = leaf(playout)                   otherwise (goal ±1, opponent control, horizon)
// Honest information: the tree plans from perceive()'s DecisionContext (the
// robot's ball estimate and encoders) and its own simulator only; it holds
// no handle to the table it plays. Without a context, or a ball, it decides
// as the decision tree does.
//
// Budget: with a deadline (PlannerConfig::deadline) the tree grows layer by
// layer and the deepest complete layer decides; playouts of a layer are
// spread over `threads` workers. As an AsyncSelector (the hardware runner)
// it plans on a thread of its own across cycles while the rods hold; the
// deadline bounds that wait.
#pragma once

#include <chrono>
#include <cstdint>
#include <future>
#include <memory>
#include <optional>
#include <vector>

#include "kicker/agents/baselines/decision_tree.h"
#include "kicker/agents/planning/leaf_value.h"
#include "kicker/agents/planning/planner_config.h"
#include "kicker/agents/planning/playout.h"
#include "kicker/agents/planning/reaction_counts.h"
#include "kicker/env/gym/vector_env.h"
#include "kicker/env/mdp/async_selector.h"
#include "kicker/env/mdp/selector.h"

namespace kicker {

class PlanningTree final : public Selector, public AsyncSelector {
 public:
  // `utilities` (one per MDP state): the table's, for leaf "table"
  PlanningTree(const PlanningModel& model, const MdpModel& mdp, const PlannerConfig& config,
               std::vector<double> utilities = {});
  ~PlanningTree() override;

  void perceive(const DecisionContext& context) override { context_ = context; }
  MdpAction choose(MdpState state, const ActionMask& mask) override;
  void observe(const Transition& t) override;
  std::optional<MdpAction> poll(MdpState state, const ActionMask& mask) override;

  struct Stats {
    std::int64_t decisions = 0, planned = 0;  // decisions, of them planned (not the fallback)
    std::int64_t playouts = 0, unplayed = 0;  // playouts run; of them not reproducing the decision
    std::int64_t nodes = 0;                   // nodes expanded
    std::int64_t cycles = 0;                  // control cycles simulated
    int last_depth = 0;                       // layers complete at the last decision
    std::int64_t last_playouts = 0, last_nodes = 0;
    double last_seconds = 0;                  // wall-clock time of the last decision
  };
  const Stats& stats() const { return stats_; }
  const ReactionCounts& counts() const { return counts_; }
  // the root's actions and their values at the last planned decision
  struct ActionValue {
    MdpAction action;
    double value;
  };
  const std::vector<ActionValue>& last_values() const { return last_values_; }

 private:
  struct Edge {
    MdpAction action;
    int reaction;
    int sample;  // which of the pair's playouts
    double p;    // the reaction's probability, normalized over the node's reactions, over the samples
    PlayoutResult result;
    int child = -1;  // index of the child node (a planning state reached)
  };
  struct Node {
    PlanningNode start;
    OwnedMask mask;
    int layer = 0;
    double leaf = 0;  // its value when not expanded
    bool expanded = false;
    std::vector<Edge> edges;
  };
  MdpAction plan(MdpState state, const ActionMask& mask, std::optional<DecisionContext> context);
  std::vector<MdpAction> candidates(MdpState state, const ActionMask& mask, int layer);
  std::vector<int> reactions_for(MdpState state, int layer) const;
  // expands every node of `frontier`; false when the deadline passed first
  bool expand(const std::vector<int>& frontier);
  double value(int node) const;
  double q(const Edge& e) const;
  bool past_deadline() const;

  PlannerConfig config_;
  PlanningModel model_;
  const MdpModel& mdp_;
  DecisionTreeSelector fallback_;
  LeafValue leaf_;
  ReactionCounts counts_;
  std::vector<std::unique_ptr<PlayoutWorker>> workers_;
  std::unique_ptr<ThreadPool> pool_;
  std::optional<DecisionContext> context_;
  std::vector<Node> tree_;
  std::chrono::steady_clock::time_point started_;
  Stats stats_;
  std::vector<ActionValue> last_values_;
  // the decision waiting for its transition: what each reaction predicted
  struct Pending {
    MdpState state;
    MdpAction action;
    std::vector<std::optional<Prediction>> predicted;
  };
  std::optional<Pending> pending_;
  // poll(): the plan running on its own thread, its mask's bits, and the
  // transitions observed meanwhile (counted once it is done)
  std::future<MdpAction> running_;
  OwnedMask running_mask_;
  std::vector<Transition> deferred_;
};

}  // namespace kicker
