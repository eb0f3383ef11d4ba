#include "kicker/agents/training/curve.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "kicker/agents/adp/fixed_policy.h"
#include "kicker/agents/baselines/decision_tree.h"
#include "kicker/agents/training/intervals.h"

namespace kicker {
namespace {

std::string hours_label(double h) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g h", h);
  return buf;
}

// plays the evaluation with a converged copy of `agent` for every game
PlayStats evaluate_table(const MdpEnvConfig& env, const AdpAgent& agent, const EvalOptions& eval,
                         const std::function<void(int)>& on_game) {
  AdpAgent frozen(agent);
  fix_policy(frozen);
  EvalOptions o = eval;
  o.shared = false;
  return evaluate(
      env,
      [&](int, std::uint64_t seed) -> std::unique_ptr<Selector> {
        auto a = std::make_unique<AdpAgent>(frozen);
        a->reseed(seed);
        return a;
      },
      o, on_game);
}

nlohmann::json point_json(const CurveResult::Point& p) {
  const PlayStats& s = p.stats;
  const Interval share = wilson_interval(s.goals_for, s.goals_for + s.goals_against);
  const Interval gf = poisson_rate_interval(s.goals_for, s.hours());
  const Interval ga = poisson_rate_interval(s.goals_against, s.hours());
  nlohmann::json j = s.to_json();
  j["label"] = p.label;
  j["pretraining_hours"] = p.hours;
  j["pretraining_transitions"] = p.transitions;
  j["goal_share"] = goal_share(s);
  j["goal_share_ci95"] = {share.lo, share.hi};
  j["goals_for_per_hour_ci95"] = {gf.lo, gf.hi};
  j["goals_against_per_hour_ci95"] = {ga.lo, ga.hi};
  return j;
}

}  // namespace

double goal_share(const PlayStats& s) {
  const std::int64_t goals = s.goals_for + s.goals_against;
  return goals > 0 ? static_cast<double>(s.goals_for) / static_cast<double>(goals) : 0;
}

CurveResult run_curve(const MdpEnvConfig& env, const AdpConfig& adp, const CurveOptions& options,
                      const CurveProgress& progress) {
  if (options.hours.empty()) throw std::invalid_argument("the curve needs at least one amount of pretraining");
  for (std::size_t i = 0; i < options.hours.size(); ++i)
    if (!(options.hours[i] >= 0) || (i > 0 && !(options.hours[i] > options.hours[i - 1])))
      throw std::invalid_argument("the hours of the curve must be increasing and not negative");
  auto report = [&](const std::string& phase, const std::string& label, double done, double total) {
    if (progress) progress(phase, label, done, total);
  };
  auto eval_progress = [&](const std::string& label) {
    return [&, label](int done) { report("eval", label, done, options.eval.games); };
  };

  CurveResult r;
  TrainOptions t = options.train;
  t.transitions = 0;
  t.sim_hours = 0;
  Trainer trainer(env, adp, t);
  if (options.before_training) options.before_training(trainer);
  for (double h : options.hours) {
    const std::string label = hours_label(h);
    if (h > 0) {
      trainer.set_targets(0, h);
      report("train", label, trainer.stats().hours(), h);
      trainer.run([&](const Trainer& tr) {
        report("train", label, tr.stats().hours(), h);
        return true;
      });
    }
    CurveResult::Point p;
    p.label = label;
    p.hours = trainer.stats().hours();
    p.transitions = trainer.stats().total_transitions();
    p.stats = evaluate_table(env, trainer.agent(), options.eval, eval_progress(label));
    r.points.push_back(std::move(p));
  }
  r.table = trainer.table();
  if (!options.baselines) return r;

  const MdpModel model(env.dribble);
  // the robot without pretraining: an untrained table that learns as it plays
  {
    AdpAgent untrained(model, adp, rewards_of(env), options.eval.seed);
    EvalOptions o = options.eval;
    o.shared = true;
    CurveResult::Point p;
    p.label = "untrained (learning)";
    p.stats = evaluate(
        env,
        [&](int, std::uint64_t seed) -> std::unique_ptr<Selector> {
          auto a = std::make_unique<AdpAgent>(untrained);
          a->reseed(seed);
          return a;
        },
        o, eval_progress(p.label));
    r.untrained = std::move(p);
  }
  {
    EvalOptions o = options.eval;
    o.shared = false;
    CurveResult::Point p;
    p.label = "decision tree";
    p.stats = evaluate(
        env, [&](int, std::uint64_t) -> std::unique_ptr<Selector> { return std::make_unique<DecisionTreeSelector>(model); },
        o, eval_progress(p.label));
    r.decision_tree = std::move(p);
  }
  return r;
}

nlohmann::json curve_json(const CurveResult& r) {
  nlohmann::json j;
  j["points"] = nlohmann::json::array();
  for (const CurveResult::Point& p : r.points) j["points"].push_back(point_json(p));
  if (r.untrained) j["untrained"] = point_json(*r.untrained);
  if (r.decision_tree) j["decision_tree"] = point_json(*r.decision_tree);
  return j;
}

LineChart curve_chart(const CurveResult& r, const std::string& title) {
  LineChart c;
  c.title = title;
  c.x_label = "simulated hours of pretraining (the table evaluated without learning)";
  c.y_label = "goal share (95% interval)";
  c.y_max = 1.0;
  const double n = static_cast<double>(r.points.size());
  c.x_max = n;
  LineChart::Series table{"pretrained table", {}, {}, {}, {}};
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    const PlayStats& s = r.points[i].stats;
    const Interval ci = wilson_interval(s.goals_for, s.goals_for + s.goals_against);
    const double x = static_cast<double>(i) + 0.5;
    table.x.push_back(x);
    table.y.push_back(goal_share(s));
    table.lo.push_back(ci.lo);
    table.hi.push_back(ci.hi);
    c.x_ticks.emplace_back(x, r.points[i].label);
  }
  c.series.push_back(std::move(table));
  // a baseline: its share as a line across, its interval at the right end
  auto baseline = [&](const CurveResult::Point& p, double end) {
    const Interval ci = wilson_interval(p.stats.goals_for, p.stats.goals_for + p.stats.goals_against);
    const double y = goal_share(p.stats);
    c.series.push_back({p.label, {0.25, end}, {y, y}, {y, ci.lo}, {y, ci.hi}});
  };
  if (r.untrained) baseline(*r.untrained, n - 0.3);
  if (r.decision_tree) baseline(*r.decision_tree, n - 0.15);
  c.series.push_back({"50%", {0.0, n}, {0.5, 0.5}, {}, {}});
  return c;
}

}  // namespace kicker
