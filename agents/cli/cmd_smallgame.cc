// kicker smallgame: thesis Fig. 7.8 — learning the Single-Dribble module in
// the small game (§7.2: attacker only). Each episode the opponent's
// defender passes the ball to the robot's attacker; success is a goal,
// failure the ball lost (or the pass not caught). Both runs start with the
// same 139 DribbleKick transitions recorded in an earlier session of the
// small game (the ball at rest at the attacker); one learns from zero
// episodes, the other starts from a pretrained table of the full game. At
// stages of learning a copy with learning off plays ten evaluation passes;
// the curve is the success rate of those evaluations, averaged over
// repeats (repeat r: the same seeds in both runs; repeats run in parallel).
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <mutex>

#include "cli_args.h"
#include "commands.h"
#include "env_args.h"
#include "progress.h"
#include "kicker/agents/adp/table_file.h"
#include "kicker/agents/training/small_game.h"
#include "kicker/agents/training/trainer.h"
#include "kicker/agents/training/intervals.h"
#include "kicker/env/games/plots.h"
#include "kicker/env/world/paths.h"

namespace kicker::cli {

int cmd_smallgame(int argc, char** argv) {
  CliArgs args("smallgame",
               "Thesis Fig. 7.8: the small game of 7.2 (attacker only: KickImmediately fixed to DoNothing,\n"
               "DribbleKick only KickFastForward, no PassLongBack), the ball passed from the opponent's defender\n"
               "to the robot's attacker each episode, Single-Dribble. Both runs start with the DribbleKick\n"
               "transitions of an earlier session; one learns from scratch, one from the pretrained --table.\n"
               "Evaluations of --passes passes (learning off) every --every episodes: success rate vs episodes.",
               {{"table", "FILE", "the pretrained Single-Dribble table (kicker train)", "assets/tables/blocked_single_30h.table"},
                {"opponent", "clear|centered|blocked|dynamic", "the scripted opponent", "blocked"},
                {"dribble", "single", "the Dribble form (Fig. 7.8: single)", "single"},
                {"episodes", "N", "learning episodes", "120"},
                {"every", "E", "episodes between evaluations", "10"},
                {"passes", "P", "passes per evaluation (the thesis: 10)", "10"},
                {"kicks", "K", "DribbleKick transitions learned before, loaded at the start (the thesis: 139)", "139"},
                {"repeats", "R", "independent repeats averaged", "8"},
                {"seconds", "T", "time limit of an episode (s of play)", "30"},
                {"threads", "K", "threads (repeats in parallel)", "2"},
                {"seed", "S", "random seed", "1"},
                {"plot", "F.png", "draw both success curves (Fig. 7.8)", ""},
                {"json", "", "print the curves as JSON", ""},
                {"config", "FILE", "MdpEnv config", "configs/mdp_env.json"}});
  if (!args.parse(argc, argv)) {
    std::cout << args.help();
    return 0;
  }
  MdpEnvConfig env = small_game_env(mdp_env_from_args(args, "smallgame", false), args.number("seconds"));
  if (env.dribble != DribbleForm::Single) throw UsageError("kicker smallgame: Fig. 7.8 learns the Single-Dribble module (--dribble single)");
  Fig78Options o;
  o.episodes = static_cast<int>(args.integer("episodes"));
  o.every = static_cast<int>(args.integer("every"));
  o.passes = static_cast<int>(args.integer("passes"));
  const int repeats = static_cast<int>(args.integer("repeats")), kicks = static_cast<int>(args.integer("kicks"));
  if (o.episodes < 1 || o.every < 1 || o.passes < 1 || repeats < 1 || kicks < 0)
    throw UsageError("kicker smallgame: --episodes, --every, --passes and --repeats must be positive, --kicks at least 0");
  const std::uint64_t seed = args.seed("seed");
  const MdpModel model(env.dribble);

  // the pretrained table: its counts start the pretrained run; its ADP
  // config, rewards and transient rules are those of both runs
  const std::string table_file = args.str("table");
  const TableData data = load_table(data_path(table_file), DribbleForm::Single);
  env.player = data.player;

  // "the 139 DribbleKick transitions learned before"
  int prelim_episodes = 0;
  const std::vector<Transition> learned_before =
      record_dribble_kicks(small_game_at_rest_env(env, env.episode_seconds), data.config, data.rewards, kicks,
                           derive_seed(seed, 7), &prelim_episodes);
  int prelim_goals = 0;
  for (const Transition& t : learned_before) prelim_goals += t.next == kOpponentGoal;

  std::vector<Fig78Run> scratch(static_cast<std::size_t>(repeats)), pretrained(scratch.size());
  Progress bar("small game", 2 * repeats, "runs");
  int done = 0;
  std::mutex mutex;
  ThreadPool pool(static_cast<int>(args.integer("threads")));
  pool.run(2 * repeats, [&](int job) {
    const auto k = static_cast<std::size_t>(job / 2);
    const bool from_table = job % 2 == 1;
    AdpAgent agent(model, data.config, data.rewards, derive_seed(seed, k, 9));
    if (from_table) data.apply_to(agent);
    agent.restrict_actions([&](MdpState s, MdpAction x) { return small_game_keeps(model, s, x); });
    for (const Transition& t : learned_before) agent.observe(t);
    Fig78Options ro = o;
    ro.seed = derive_seed(seed, k, 0);
    Fig78Run run = run_fig78(env, agent, ro);
    std::lock_guard<std::mutex> lock(mutex);
    (from_table ? pretrained : scratch)[k] = std::move(run);
    bar.update(++done);
  });
  bar.finish();

  const std::vector<int>& stages = scratch[0].stages;
  const std::size_t n = stages.size();
  // per stage: goals over all repeats' passes, and the rate
  auto totals = [&](const std::vector<Fig78Run>& runs, std::vector<int> Fig78Run::*field) {
    std::vector<int> t(n, 0);
    for (const Fig78Run& r : runs)
      for (std::size_t i = 0; i < n; ++i) t[i] += (r.*field)[i];
    return t;
  };
  const int per_stage = repeats * o.passes;
  auto rates = [&](const std::vector<int>& goals) {
    std::vector<double> r;
    for (int g : goals) r.push_back(static_cast<double>(g) / per_stage);
    return r;
  };
  // the thesis's (b): averaged within ±10 episodes
  auto smooth = [&](const std::vector<double>& v) {
    std::vector<double> s;
    for (std::size_t i = 0; i < n; ++i) {
      double sum = 0;
      int m = 0;
      for (std::size_t j = 0; j < n; ++j)
        if (std::abs(stages[j] - stages[i]) <= 10) sum += v[j], ++m;
      s.push_back(sum / m);
    }
    return s;
  };
  const std::vector<int> gs = totals(scratch, &Fig78Run::goals), gp = totals(pretrained, &Fig78Run::goals);
  const std::vector<int> cs = totals(scratch, &Fig78Run::caught), cp = totals(pretrained, &Fig78Run::caught);
  const std::vector<double> rs = rates(gs), rp = rates(gp);
  // the stage at 60 episodes (or the last before it)
  std::size_t at60 = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (stages[i] <= 60) at60 = i;
  auto wilson_json = [&](int goals) {
    const Interval w = wilson_interval(goals, per_stage);
    return nlohmann::json{{"rate", static_cast<double>(goals) / per_stage}, {"lo", w.lo}, {"hi", w.hi}};
  };

  // where the evaluation passes ended, over every stage and repeat
  auto ends_json = [&](const std::vector<Fig78Run>& runs) {
    nlohmann::json j = nlohmann::json::object();
    for (int e = 0; e < kNumSmallGameEnds; ++e) {
      int n_end = 0, goals = 0;
      for (const Fig78Run& r : runs) n_end += r.ends[static_cast<std::size_t>(e)], goals += r.end_goals[static_cast<std::size_t>(e)];
      j[small_game_end_name(static_cast<SmallGameEnd>(e))] = {{"passes", n_end}, {"goals", goals}};
    }
    return j;
  };

  if (!args.optional_str("plot").empty()) {
    LineChart chart{"Fig. 7.8: the small game, Single-Dribble, vs " + env.opponent,
                    "episodes learned", "success rate (" + std::to_string(per_stage) + " passes per point)", {},
                    static_cast<double>(stages.back()), 0.0, {}};
    LineChart::Series a{"from scratch", {}, rs, {}, {}}, b{"after pretraining", {}, rp, {}, {}};
    // the thesis's (real table): "around 0.3 after 60 episodes"
    LineChart::Series thesis{"thesis, after 60 episodes", {60.0, static_cast<double>(std::max(stages.back(), 60))}, {0.3, 0.3}, {}, {}};
    for (int s : stages) {
      a.x.push_back(s);
      b.x.push_back(s);
    }
    double top = 0.3;
    for (double v : rs) top = std::max(top, v);
    for (double v : rp) top = std::max(top, v);
    chart.y_max = std::min(1.0, 1.2 * top);
    chart.x_max = std::max(chart.x_max, 60.0);
    chart.series = {a, b, thesis};
    draw_line_chart(chart, args.optional_str("plot"));
  }
  if (args.flag("json")) {
    std::cout << nlohmann::json{{"opponent", env.opponent},
                                {"table", table_file},
                                {"episodes", o.episodes},
                                {"every", o.every},
                                {"passes", o.passes},
                                {"repeats", repeats},
                                {"seed", seed},
                                {"learned_before", {{"dribble_kicks", learned_before.size()}, {"goals", prelim_goals}, {"episodes", prelim_episodes}}},
                                {"stages", stages},
                                {"scratch", {{"goals", gs}, {"caught", cs}, {"rate", rs}, {"smoothed", smooth(rs)}, {"ended_in", ends_json(scratch)}}},
                                {"pretrained", {{"goals", gp}, {"caught", cp}, {"rate", rp}, {"smoothed", smooth(rp)}, {"ended_in", ends_json(pretrained)}}},
                                {"at", {{"episodes", stages[at60]}, {"scratch", wilson_json(gs[at60])}, {"pretrained", wilson_json(gp[at60])}}},
                                {"start", {{"scratch", wilson_json(gs[0])}, {"pretrained", wilson_json(gp[0])}}}}
                     .dump(2)
              << "\n";
    return 0;
  }
  std::printf("small game (Single dribble, pass from the opponent defender) vs %s: %d repeats, %d passes per evaluation\n",
              env.opponent.c_str(), repeats, o.passes);
  std::printf("learned before: %zu DribbleKick transitions (%d goals) from %d episodes with the ball at rest at the attacker\n",
              learned_before.size(), prelim_goals, prelim_episodes);
  std::printf("%9s  %-24s  %-24s\n", "episodes", "from scratch", "after pretraining");
  for (std::size_t i = 0; i < n; ++i)
    std::printf("%9d  %5.3f (%3d/%d, %3d caught)  %5.3f (%3d/%d, %3d caught)\n", stages[i], rs[i], gs[i], per_stage, cs[i],
                rp[i], gp[i], per_stage, cp[i]);
  for (const auto& [name, runs] : {std::pair<const char*, const std::vector<Fig78Run>*>{"from scratch", &scratch}, {"after pretraining", &pretrained}}) {
    std::printf("%s, where the %d evaluation passes ended:", name, static_cast<int>(n) * per_stage);
    const nlohmann::json j = ends_json(*runs);
    for (const auto& [end, v] : j.items()) std::printf(" %s %d (%d goals);", end.c_str(), v["passes"].get<int>(), v["goals"].get<int>());
    std::printf("\n");
  }
  const Interval w0 = wilson_interval(gs[at60], per_stage), w1 = wilson_interval(gp[at60], per_stage);
  std::printf("after %d episodes: from scratch %.3f [%.3f, %.3f], after pretraining %.3f [%.3f, %.3f] (95 %% Wilson); thesis: about 0.3\n",
              stages[at60], rs[at60], w0.lo, w0.hi, rp[at60], w1.lo, w1.hi);
  return 0;
}

}  // namespace kicker::cli
