// The pretraining curve (kicker curve): what a table is worth after each
// amount of simulated pretraining. One Trainer runs on from point to point
// (the table after 2 h is the 1 h table trained on, exactly as one run to
// 2 h); after each point a copy of its table, converged, plays N games
// without learning against the opponent (evaluate(), the same seeds at
// every point). Beside them: the untrained table learning as it plays
// (the robot without pretraining) and KiRo's decision tree, on the same
// games. Each result has its 95 % intervals (intervals.h).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "kicker/agents/training/evaluator.h"
#include "kicker/agents/training/trainer.h"
#include "kicker/env/games/plots.h"

namespace kicker {

struct CurveOptions {
  std::vector<double> hours;  // simulated hours of pretraining, increasing (0: the untrained table)
  TrainOptions train;         // envs, threads, seed, round_seconds (the targets are set per point)
  EvalOptions eval;           // games, seed, threads (shared: ignored)
  bool baselines = true;      // the untrained table learning as it plays, and the decision tree
  // called before the pretraining of the first point with the trainer's
  // agent (the sweep, agents/training/sweep.h, puts its counts there)
  std::function<void(Trainer&)> before_training;
};

struct CurveResult {
  struct Point {
    std::string label;       // "2 h", "untrained (learning)", "decision tree"
    double hours = 0;        // pretraining played (the rounds' whole time)
    std::int64_t transitions = 0;
    PlayStats stats;         // the evaluation
  };
  std::vector<Point> points;  // one per CurveOptions::hours
  std::optional<Point> untrained, decision_tree;
  TableData table;            // the table after the longest pretraining (Trainer::table())
};

// what happens while the curve runs: "train" (done and total in simulated
// hours) or "eval" (in games), and the point's label
using CurveProgress =
    std::function<void(const std::string& phase, const std::string& label, double done, double total)>;

CurveResult run_curve(const MdpEnvConfig& env, const AdpConfig& adp, const CurveOptions& options,
                      const CurveProgress& progress = {});

// the goal share (for / all goals) of an evaluation, 0 without goals
double goal_share(const PlayStats& s);
// every point with its share, goals per hour, and their 95 % intervals
nlohmann::json curve_json(const CurveResult& r);
// goal share against hours of pretraining, with the baselines as lines
LineChart curve_chart(const CurveResult& r, const std::string& title);

}  // namespace kicker
