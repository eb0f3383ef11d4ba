// kicker players: Dynamic vs Blocked weighting after a change of player
// (thesis §5.3.2; agents/training/change_of_player.h). A table's agent
// learns on through chains of scripted players, a stranger every K games;
// the goal share per game after a change (pooled over changes and chains,
// 95 % Wilson intervals), the pre-change share, and the games until the
// share is back, for each weighting on the same seeds.
#include <cstdio>
#include <iostream>
#include <mutex>

#include "cli_args.h"
#include "commands.h"
#include "env_args.h"
#include "progress.h"
#include "kicker/agents/adp/table_file.h"
#include "kicker/agents/training/change_of_player.h"
#include "kicker/agents/training/trainer.h"
#include "kicker/env/games/plots.h"
#include "kicker/env/opponents/registry.h"
#include "kicker/env/world/paths.h"

namespace kicker::cli {

namespace {

nlohmann::json share_json(const Share& s) {
  const Interval w = s.interval();
  return {{"won", s.won}, {"decided", s.decided}, {"share", s.share()}, {"lo", w.lo}, {"hi", w.hi}};
}

}  // namespace

int cmd_players(int argc, char** argv) {
  CliArgs args("players",
               "A change of player (thesis 5.3.2): a table learns on through chains of scripted players, a new\n"
               "player (a stranger) every --change-every games. Prints the goal share per game after a change\n"
               "(pooled over changes and chains, 95 % Wilson intervals), the pre-change share (the last half of\n"
               "each player's games) and the games until the share is back, Dynamic vs Blocked weighting on the\n"
               "same seeds.",
               {{"table", "FILE", "the table the agent starts from (kicker train)", "assets/tables/blocked_combined_30h.table"},
                {"opponent", "clear|centered|blocked|dynamic", "the scripted opponent model", "dynamic"},
                {"dribble", "combined|single|targetlist", "(the table has its own)", "combined"},
                {"change-every", "K", "games per player", "10"},
                {"changes", "C", "changes of player per chain", "20"},
                {"chains", "N", "independent chains from the table", "1"},
                {"weighting", "both|dynamic|blocked", "the opponent model of the learner", "both"},
                {"seconds", "T", "time limit per game (s of play)", ""},
                {"threads", "K", "threads (chains and weightings in parallel)", "2"},
                {"seed", "S", "random seed", "1"},
                {"plot", "F.png", "draw the share per game after a change", ""},
                {"json", "", "print the results as JSON", ""},
                {"config", "FILE", "MdpEnv config", "configs/mdp_env.json"}});
  if (!args.parse(argc, argv)) {
    std::cout << args.help();
    return 0;
  }
  MdpEnvConfig env = mdp_env_from_args(args, "players", true);
  PlayerChangeOptions o;
  o.games_per_player = static_cast<int>(args.integer("change-every"));
  o.changes = static_cast<int>(args.integer("changes"));
  o.chains = static_cast<int>(args.integer("chains"));
  o.seed = args.seed("seed");
  if (o.games_per_player < 1 || o.changes < 1 || o.chains < 1)
    throw UsageError("kicker players: --change-every, --changes and --chains must be at least 1");
  if (!is_scripted_opponent(env.opponent))
    throw UsageError("kicker players: --opponent must be a scripted model with players (clear, centered, blocked or dynamic), not '" +
                     env.opponent + "'");
  std::vector<Weighting> weightings;
  const std::string w = args.str("weighting");
  if (w == "both") weightings = {Weighting::Dynamic, Weighting::Blocked};
  else if (std::optional<Weighting> one = weighting_from_name(w)) weightings = {*one};
  else throw UsageError("kicker players: --weighting must be both, dynamic or blocked");

  const std::string table_file = args.str("table");
  const TableData data = load_table(data_path(table_file));
  env.dribble = data.form;
  env.player = data.player;  // the transient rules saved with the table
  const MdpModel model(env.dribble);
  AdpAgent start(model, data.config, data.rewards, o.seed);
  data.apply_to(start);
  start.iterate_offline();

  const int nw = static_cast<int>(weightings.size());
  std::vector<std::vector<ChainGames>> games(static_cast<std::size_t>(nw), std::vector<ChainGames>(static_cast<std::size_t>(o.chains)));
  const int per_chain = (o.changes + 1) * o.games_per_player;
  Progress bar("players vs " + env.opponent, nw * o.chains * per_chain, "games");
  int done = 0;
  std::mutex mutex;
  ThreadPool pool(static_cast<int>(args.integer("threads")));
  pool.run(nw * o.chains, [&](int job) {
    const int wi = job % nw, chain = job / nw;
    AdpAgent agent(start);
    agent.set_weighting(weightings[static_cast<std::size_t>(wi)]);
    ChainGames g = play_player_chain(env, agent, o, chain, [&] {
      std::lock_guard<std::mutex> lock(mutex);
      bar.update(++done);
    });
    std::lock_guard<std::mutex> lock(mutex);
    games[static_cast<std::size_t>(wi)][static_cast<std::size_t>(chain)] = std::move(g);
  });
  bar.finish();

  std::vector<PlayerChangeSummary> sums;
  for (int i = 0; i < nw; ++i) sums.push_back(summarize_player_changes(games[static_cast<std::size_t>(i)], o));

  if (!args.optional_str("plot").empty()) {
    LineChart chart{"Goal share after a change of player (vs " + env.opponent + ", " +
                        std::to_string(o.changes * o.chains) + " changes)",
                    "game after the change", "goal share (robot's goals / goals)", {},
                    static_cast<double>(o.games_per_player), 1.0, {}};
    for (int i = 0; i < nw; ++i) {
      const char* name = weighting_name(weightings[static_cast<std::size_t>(i)]);
      LineChart::Series after{name, {}, {}, {}, {}}, pre{std::string(name) + ", before", {}, {}, {}, {}};
      for (int j = 0; j < o.games_per_player; ++j) {
        after.x.push_back(j + 1);
        after.y.push_back(sums[static_cast<std::size_t>(i)].after[static_cast<std::size_t>(j)].share());
      }
      pre.x = {1.0, static_cast<double>(o.games_per_player)};
      pre.y = {sums[static_cast<std::size_t>(i)].pre.share(), sums[static_cast<std::size_t>(i)].pre.share()};
      chart.series.push_back(after);
      chart.series.push_back(pre);
    }
    draw_line_chart(chart, args.optional_str("plot"));
  }
  if (args.flag("json")) {
    nlohmann::json j{{"table", table_file},       {"opponent", env.opponent},   {"change_every", o.games_per_player},
                     {"changes", o.changes},      {"chains", o.chains},         {"seed", o.seed},
                     {"weightings", nlohmann::json::object()}};
    for (int i = 0; i < nw; ++i) {
      const PlayerChangeSummary& s = sums[static_cast<std::size_t>(i)];
      nlohmann::json after = nlohmann::json::array();
      for (const Share& a : s.after) after.push_back(share_json(a));
      j["weightings"][weighting_name(weightings[static_cast<std::size_t>(i)])] =
          {{"pre", share_json(s.pre)}, {"after", after}, {"all_after", share_json(s.all_after)}, {"recovery_games", s.recovery_games}};
    }
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::printf("%s vs %s: %d chains of %d players, a change every %d games (%d changes)\n", table_file.c_str(),
              env.opponent.c_str(), o.chains, o.changes + 1, o.games_per_player, o.changes * o.chains);
  for (int i = 0; i < nw; ++i) {
    const PlayerChangeSummary& s = sums[static_cast<std::size_t>(i)];
    const Interval p = s.pre.interval(), a = s.all_after.interval();
    std::printf("%s weighting: before a change %.3f [%.3f, %.3f] (%d/%d); after it %.3f [%.3f, %.3f] (%d/%d); back after %d games%s\n",
                weighting_name(weightings[static_cast<std::size_t>(i)]), s.pre.share(), p.lo, p.hi, s.pre.won, s.pre.decided,
                s.all_after.share(), a.lo, a.hi, s.all_after.won, s.all_after.decided, s.recovery_games,
                s.recovery_games == o.games_per_player ? " (not within the player's games)" : "");
    for (std::size_t j = 0; j < s.after.size(); ++j) {
      const Interval g = s.after[j].interval();
      std::printf("  game %2zu after the change: %.3f [%.3f, %.3f] (%d/%d)\n", j + 1, s.after[j].share(), g.lo, g.hi,
                  s.after[j].won, s.after[j].decided);
    }
  }
  return 0;
}

}  // namespace kicker::cli
