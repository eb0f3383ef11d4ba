// kicker play: full games in MdpEnv against a scripted opponent, the robot's
// decisions made by a selector (random, KiRo's decision tree, or a table's
// converged policy); prints goals, module transitions and the states
// visited, and can film the games from above.
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_args.h"
#include "console_args.h"
#include "kicker/agents/console/sim_console.h"
#include "commands.h"
#include "env_args.h"
#include "progress.h"
#include "kicker/agents/adp/fixed_policy.h"
#include "kicker/agents/adp/table_file.h"
#include "kicker/agents/baselines/decision_tree.h"
#include "kicker/agents/planning/planner_setup.h"
#include "planner_args.h"
#include "kicker/agents/training/trainer.h"
#include "kicker/env/gym/mdp_env.h"
#include "kicker/env/mdp/selector.h"
#include "kicker/env/opponents/scripted_opponent.h"
#include "kicker/env/sim/renderer.h"
#include "top_video.h"
#include "kicker/env/world/paths.h"

namespace kicker::cli {

int cmd_play(int argc, char** argv) {
  std::vector<CliArgs::Option> options = {{"opponent", "clear|centered|blocked|dynamic", "the scripted opponent", "centered"},
                {"selector", "random|decision-tree|planner", "who decides at the robot's decision points (without --table)", "random"},
                {"table", "FILE", "a table written by kicker train: its converged policy decides (not learning)", ""},
                {"dribble", "combined|single|targetlist", "the Dribble form", "combined"},
                {"games", "N", "games to play", "1"},
                {"players", "K", "scripted opponents: game g meets player g mod K, each with skills drawn from the profile (0: the nominal player)", "0"},
                {"seed", "S", "random seed (game i uses seed S + i)", "1"},
                {"seconds", "T", "time limit per game (s of play)", ""},
                {"video", "FILE", "write the games, one after the other, as a video (.mp4 or .avi)", ""},
                {"json", "", "print the results as JSON", ""},
                {"config", "FILE", "MdpEnv config", "configs/mdp_env.json"},
                console_option()};
  for (CliArgs::Option& o : planner_options()) options.push_back(o);
  CliArgs args("play",
               "Play full games of the MDP (MdpEnv) against a scripted opponent. Each game lasts\n"
               "until a goal or the time limit; decisions come from the selector.",
               std::move(options));
  if (!args.parse(argc, argv)) {
    std::cout << args.help();
    return 0;
  }
  MdpEnvConfig config = mdp_env_from_args(args, "play", true);
  const std::string selector_name = args.str("selector"), table_file = args.optional_str("table");
  if (selector_name != "random" && selector_name != "decision-tree" && selector_name != "planner")
    throw UsageError("kicker play: --selector must be random, decision-tree or planner");
  std::optional<TableData> table;
  if (!table_file.empty()) {
    table = load_table(table_file);
    config.dribble = table->form;
    config.player = table->player;  // the rules saved with the table
  }
  const MdpModel model(config.dribble);
  std::unique_ptr<AdpAgent> policy;
  if (table) {
    policy = std::make_unique<AdpAgent>(model, table->config, table->rewards, 1);
    table->apply_to(*policy);
    fix_policy(*policy);
  }
  const DecisionTreeSelector tree(model);
  std::optional<PlannerSetup> planner;
  if (selector_name == "planner" && !table)
    planner = planner_setup(planner_config_from_args(args, "play"), config, planner_scratch_dir());
  std::int64_t games = args.integer("games");
  if (games < 1) throw UsageError("kicker play: --games must be at least 1");
  const std::uint64_t seed = args.seed("seed");
  const std::int64_t players = args.integer("players");
  if (players < 0) throw UsageError("kicker play: --players must be >= 0");

  MdpEnv env(config);
  std::unique_ptr<TopVideo> video;
  std::string video_path = args.has("video") ? args.str("video") : "";
  if (!video_path.empty()) video = std::make_unique<TopVideo>(env.sim(), video_path);
  // the console: the game live, the games' progress, the table's utilities
  std::unique_ptr<ConsoleServer> server =
      open_console(args, config.sim.table, model, {"play", table ? table_file : selector_name, {"stop"}, true});
  std::unique_ptr<SimConsole> console;
  if (server) console = std::make_unique<SimConsole>(*server, "play", 0);
  if (video || console)
    env.set_cycle_observer([&](const SimTable& sim) {
      if (video) video->cycle(sim);
      if (console) console->cycle(sim, env.player());
    });

  int goals_for = 0, goals_against = 0, decisions = 0, kicks = 0, truncated = 0, abandoned = 0;
  std::int64_t transitions = 0;
  double seconds = 0;
  std::map<std::string, int> by_module;
  std::vector<int> visits(kNumMdpStates, 0);  // states entered (decision points and transition ends)
  Progress bar("play vs " + config.opponent, static_cast<double>(games), "games");
  for (std::int64_t g = 0; g < games; ++g) {
    RandomSelector random(seed * 1000003ULL + static_cast<std::uint64_t>(g));
    DecisionTreeSelector decision_tree = tree;
    std::unique_ptr<PlanningTree> planning = planner ? make_planning_tree(*planner, model) : nullptr;
    Selector& selector = policy     ? static_cast<Selector&>(*policy)
                         : planning ? static_cast<Selector&>(*planning)
                         : selector_name == "decision-tree" ? static_cast<Selector&>(decision_tree)
                                                            : static_cast<Selector&>(random);
    if (players > 0) {
      auto* scripted = dynamic_cast<ScriptedOpponent*>(&env.opponent());
      if (!scripted) throw UsageError("kicker play: --players needs a scripted opponent");
      scripted->set_player(static_cast<int>(g % players));
    }
    auto [state, info] = env.reset(seed + static_cast<std::uint64_t>(g));
    ++visits[state];
    for (;;) {
      selector.perceive(decision_context(env.player().world()));
      MdpAction a = selector.choose(MdpState{state}, info.action_mask);
      if (console) console->decided(MdpState{state}, a, env.player().decision_module(), env.sim().time());
      MdpStepResult r = env.step(a.id);
      ++decisions;
      transitions += static_cast<std::int64_t>(r.info.transitions.size());
      if (console) console->serve(policy.get());  // a state's actions; "stop" ends after this game
      for (const Transition& t : r.info.transitions) {
        selector.observe(t);
        ++by_module[std::string(module_name(t.module)) + (t.credited ? " (credited)" : "")];
        if (!t.credited) ++visits[t.next.id];
      }
      state = r.observation;
      info = std::move(r.info);
      if (r.terminated || r.truncated) {
        goals_for += info.goals_for;
        goals_against += info.goals_against;
        truncated += r.truncated;
        seconds += info.sim_seconds;
        kicks += info.kicks;
        abandoned += env.player().abandoned();
        break;
      }
    }
    bar.update(static_cast<double>(g + 1));
    if (console) {
      console->progress(transitions, seconds, goals_for, goals_against, g + 1, policy.get());
      if (!console->serve(policy.get())) {
        games = g + 1;  // "stop" from the console: the games so far
        break;
      }
    }
  }
  if (video) {
    video->close();
    video.reset();
  }
  bar.finish();
  int covered = 0;
  for (int v : visits) covered += v > 0;
  const double hours = seconds / 3600.0;
  if (args.flag("json")) {
    nlohmann::json j = {{"opponent", config.opponent},
                        {"selector", table ? table_file : selector_name},
                        {"dribble", dribble_form_name(config.dribble)},
                        {"games", games},
                        {"goals_for", goals_for},
                        {"goals_against", goals_against},
                        {"truncated", truncated},
                        {"decisions", decisions},
                        {"kicks", kicks},
                        {"abandoned", abandoned},
                        {"sim_seconds", seconds},
                        {"states_visited", covered}};
    for (auto& [m, n] : by_module) j["transitions"][m] = n;
    j["states_not_visited"] = nlohmann::json::array();
    for (int i = 0; i < kNumMdpStates; ++i)
      if (!visits[static_cast<std::size_t>(i)]) j["states_not_visited"].push_back(std::string(state_name(MdpState{i})));
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("%lld games vs %s (%s dribble): goals %d for / %d against, %d time limits\n",
                static_cast<long long>(games), config.opponent.c_str(), dribble_form_name(config.dribble),
                goals_for, goals_against, truncated);
    std::printf("  %.1f s of play (%.2f goals for / %.2f against per hour), %d decisions, %d kicks\n", seconds,
                hours > 0 ? goals_for / hours : 0.0, hours > 0 ? goals_against / hours : 0.0, decisions, kicks);
    for (auto& [m, n] : by_module) std::printf("  %-28s %d transitions\n", m.c_str(), n);
    std::printf("  %d modules abandoned without a transition (timeouts, serves)\n", abandoned);
    std::printf("  states visited: %d of %d\n", covered, kNumMdpStates);
    if (!video_path.empty()) std::printf("wrote %s\n", video_path.c_str());
  }
  return 0;
}

}  // namespace kicker::cli
