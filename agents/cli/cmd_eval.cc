// kicker eval: plays N games with a pretrained table (or a baseline
// selector) against a scripted opponent and prints goals for and against
// per simulated hour and Table 7.3's time and kicks to score 10. Under
// `mpirun -n K` the independent games play across the K ranks
// (distributed.h), with the same totals.
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli_args.h"
#include "distributed.h"
#include "commands.h"
#include "env_args.h"
#include "planner_args.h"
#include "progress.h"
#include "kicker/agents/adp/table_file.h"
#include "kicker/agents/baselines/clear_model.h"
#include "kicker/agents/baselines/decision_tree.h"
#include "kicker/agents/planning/planner_setup.h"
#include "kicker/agents/training/evaluator.h"
#include "kicker/agents/training/trainer.h"
#include "kicker/env/world/paths.h"

namespace kicker::cli {

int cmd_eval(int argc, char** argv) {
  std::vector<CliArgs::Option> options = {
                {"table", "FILE", "a table written by kicker train", ""},
                {"selector", "decision-tree|clear-model|random|untrained|planner", "a baseline instead of a table", ""},
                {"opponent", "clear|centered|blocked|dynamic", "the scripted opponent", "blocked"},
                {"dribble", "combined|single|targetlist", "the Dribble form (a table has its own)", "combined"},
                {"games", "N", "games to play", "10"},
                {"players", "K", "game g meets scripted player g mod K (0: the nominal player)", "0"},
                {"learn", "", "the table goes on learning (one agent, games in order; with --players, new_player per game); the planner keeps its reaction counts from game to game (games in order, each against a fresh opponent)", ""},
                {"weighting", "blocked|dynamic", "override the table's opponent model (Dynamic: recent transitions weigh more)", ""},
                {"threads", "K", "threads (independent games; per rank under mpirun)", "2"},
                {"seconds", "T", "time limit per game (s of play)", ""},
                {"seed", "S", "random seed", "1"},
                {"config", "FILE", "MdpEnv config", "configs/mdp_env.json"},
                {"adp", "FILE", "ADP config for --selector untrained", "configs/adp.json"},
                {"json", "", "print the results as JSON", ""}};
  for (CliArgs::Option& o : planner_options()) options.push_back(o);
  CliArgs args("eval",
               "Evaluate a table or a baseline: N games (serve to goal or time limit) against a scripted\n"
               "opponent. A table plays its converged policy without learning unless --learn is given.",
               std::move(options));
  if (!args.parse(argc, argv)) {
    std::cout << args.help();
    return 0;
  }
  const std::string table_file = args.optional_str("table"), selector = args.optional_str("selector");
  if (table_file.empty() == selector.empty()) throw UsageError("kicker eval: give either --table FILE or --selector NAME");
  MdpEnvConfig env = mdp_env_from_args(args, "eval", true);

  EvalOptions o;
  o.games = static_cast<int>(args.integer("games"));
  o.seed = args.seed("seed");
  o.threads = static_cast<int>(args.integer("threads"));
  o.players = static_cast<int>(args.integer("players"));
  o.shared = args.flag("learn");
  if (o.games < 1) throw UsageError("kicker eval: --games must be at least 1");

  std::optional<TableData> data;
  if (!table_file.empty()) {
    data = load_table(table_file);
    env.dribble = data->form;
  }
  const MdpModel model(env.dribble);

  // the table's agent, converged once; each game gets a copy (or all one, learning)
  std::unique_ptr<AdpAgent> trained;
  std::string what = selector;
  if (data || selector == "untrained") {
    AdpConfig config = data ? data->config : AdpConfig::load(data_path(args.str("adp")));
    if (std::string w = args.optional_str("weighting"); !w.empty()) {
      std::optional<Weighting> parsed = weighting_from_name(w);
      if (!parsed) throw UsageError("kicker eval: --weighting must be blocked or dynamic");
      config.weighting = *parsed;
    }
    trained = std::make_unique<AdpAgent>(model, config, data ? data->rewards : rewards_of(env), o.seed);
    if (data) {
      data->apply_to(*trained);
      env.player = data->player;  // the transient rules saved with the table
      what = table_file;
    }
    trained->iterate_offline();
    trained->set_learning(o.shared);
    trained->set_plan_before_choose(o.shared);
  } else if (selector != "decision-tree" && selector != "clear-model" && selector != "random" && selector != "planner") {
    throw UsageError("kicker eval: --selector must be decision-tree, clear-model, random, untrained or planner");
  }
  // the planning tree plans on the evaluation's own simulator (mismatched by --model-error)
  std::optional<PlannerSetup> planner;
  if (selector == "planner") planner = planner_setup(planner_config_from_args(args, "eval"), env, planner_scratch_dir());
  if (o.shared && !trained && !planner)
    throw UsageError("kicker eval: --learn needs --table, --selector untrained or --selector planner");
  // the planner learns which reactions the opponent plays; the opponent is
  // the same in every game, as in the games without --learn
  o.fresh_envs = o.shared && planner;
  std::unique_ptr<PlanningTree> learning_planner = o.fresh_envs ? make_planning_tree(*planner, model) : nullptr;
  SelectorFactory make = [&](int, std::uint64_t seed) -> std::unique_ptr<Selector> {
    if (trained) {
      auto a = std::make_unique<AdpAgent>(*trained);
      a->reseed(seed);
      return a;
    }
    if (selector == "decision-tree") return std::make_unique<DecisionTreeSelector>(model);
    if (learning_planner) return std::make_unique<LentSelector>(*learning_planner);
    if (planner) return make_planning_tree(*planner, model);
    if (selector == "clear-model") return std::make_unique<ClearModelSelector>(model);
    return std::make_unique<RandomSelector>(seed);
  };
  if (o.shared && o.players > 0 && trained)
    o.before_game = [&](Selector& s, int g) {
      if (g == 0 || o.players > 1) static_cast<AdpAgent&>(s).new_player();
    };

  // under mpirun: the games across the ranks; rank 0 reports the totals
  std::unique_ptr<Distributed> ranks = Distributed::join();
  if (ranks && ranks->rank() != 0) {
    ranks->evaluate(env, make, o, {});
    return 0;
  }
  const bool spread = ranks && !o.shared;
  Progress bar("eval vs " + env.opponent, spread ? ranks->own_games(o.games) : o.games,
               spread ? "games (rank 0's share)" : "games");
  auto on_game = [&](int done) { bar.update(done); };
  PlayStats s = ranks ? ranks->evaluate(env, make, o, on_game) : evaluate(env, make, o, on_game);
  bar.finish();

  if (args.flag("json")) {
    nlohmann::json j = s.to_json();
    j["selector"] = what;
    j["opponent"] = env.opponent;
    j["dribble"] = dribble_form_name(env.dribble);
    j["seed"] = o.seed;
    if (planner) {
      j["planner"] = {{"depth", planner->config.depth}, {"model_error", planner->config.model_error},
                      {"leaf", leaf_heuristic_name(planner->config.leaf)}, {"deadline", planner->config.deadline},
                      {"learn", o.shared}};
      if (learning_planner) {
        // what the reaction counts learned over the games: each hypothesis's
        // share of the ends counted
        const ReactionCounts& c = learning_planner->counts();
        nlohmann::json shares = nlohmann::json::object();
        for (int h = 0; h < c.hypotheses(); ++h)
          shares[planner->config.reactions[static_cast<std::size_t>(h)]] = c.counted_share(h);
        j["planner"]["reactions_counted"] = shares;
      }
    }
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::printf("%s vs %s (%s dribble): %lld games, %.2f simulated hours\n", what.c_str(), env.opponent.c_str(),
              dribble_form_name(env.dribble), static_cast<long long>(s.games), s.hours());
  std::printf("  goals %lld for / %lld against: %.1f / %.1f per simulated hour (%lld time limits, %lld perceived goals overruled)\n",
              static_cast<long long>(s.goals_for), static_cast<long long>(s.goals_against), s.goals_for_per_hour(),
              s.goals_against_per_hour(), static_cast<long long>(s.truncated), static_cast<long long>(s.goals_overruled));
  if (s.goals_for > 0)
    std::printf("  to score 10 (Table 7.3): %.0f s of live play, %.0f kicks (dead balls waited %.0f s in all)\n",
                s.seconds_to_score_10(), s.kicks_to_score_10(), s.dead_seconds);
  else
    std::printf("  to score 10 (Table 7.3): no goal scored\n");
  std::printf("  %lld decisions, %lld kicks, %lld transitions\n", static_cast<long long>(s.decisions),
              static_cast<long long>(s.kicks), static_cast<long long>(s.total_transitions()));
  return 0;
}

}  // namespace kicker::cli
