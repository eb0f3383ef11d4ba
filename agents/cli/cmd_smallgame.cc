// kicker smallgame: the thesis's small game (§7.2, Fig. 7.8) — the success
// rate over episodes of a learner restricted to the attacker, from scratch
// and after pretraining in the same game, averaged over repeats. Repeat r
// plays the same evaluation episodes from scratch and pretrained (paired);
// repeats run in parallel.
#include <cstdio>
#include <iostream>
#include <mutex>

#include "cli_args.h"
#include "commands.h"
#include "env_args.h"
#include "progress.h"
#include "kicker/agents/training/small_game.h"
#include "kicker/agents/training/trainer.h"
#include "kicker/env/games/plots.h"
#include "kicker/env/world/paths.h"

namespace kicker::cli {

int cmd_smallgame(int argc, char** argv) {
  CliArgs args("smallgame",
               "The small game of thesis 7.2 (Fig. 7.8): attacker only, KickImmediately fixed to DoNothing,\n"
               "DribbleKick only KickFastForward, no PassLongBack; success rate over episodes from scratch\n"
               "and after pretraining.",
               {{"dribble", "combined|single", "the Dribble form", "combined"},
                {"opponent", "clear|centered|blocked|dynamic", "the scripted opponent", "blocked"},
                {"episodes", "N", "evaluation episodes (the thesis: 60)", "60"},
                {"pretrain", "P", "episodes of pretraining before the pretrained run", "300"},
                {"repeats", "R", "independent repeats averaged", "8"},
                {"window", "W", "episodes per point of the moving success rate", "10"},
                {"seconds", "T", "time limit of an episode (s of play)", "30"},
                {"threads", "K", "threads (repeats in parallel)", "2"},
                {"seed", "S", "random seed", "1"},
                {"plot", "F.png", "draw the success rates (Fig. 7.8)", ""},
                {"json", "", "print the curves as JSON", ""},
                {"config", "FILE", "MdpEnv config", "configs/mdp_env.json"},
                {"adp", "FILE", "ADP config", "configs/adp.json"}});
  if (!args.parse(argc, argv)) {
    std::cout << args.help();
    return 0;
  }
  MdpEnvConfig env = small_game_env(mdp_env_from_args(args, "smallgame", false), args.number("seconds"));
  const AdpConfig adp = AdpConfig::load(data_path(args.str("adp")));
  const int episodes = static_cast<int>(args.integer("episodes")), pretrain = static_cast<int>(args.integer("pretrain"));
  const int repeats = static_cast<int>(args.integer("repeats")), window = static_cast<int>(args.integer("window"));
  if (episodes < 1 || pretrain < 0 || repeats < 1 || window < 1) throw UsageError("kicker smallgame: counts must be positive");
  const std::uint64_t seed = args.seed("seed");
  const MdpModel model(env.dribble);

  std::vector<SmallGameRun> scratch(static_cast<std::size_t>(repeats)), pretrained(scratch.size());
  Progress bar("small game", repeats, "repeats");
  int done = 0;
  std::mutex mutex;
  ThreadPool pool(static_cast<int>(args.integer("threads")));
  pool.run(repeats, [&](int r) {
    const auto k = static_cast<std::size_t>(r);
    auto fresh_agent = [&] {
      auto a = std::make_unique<AdpAgent>(model, adp, rewards_of(env), derive_seed(seed, k, 9));
      a->restrict_actions([&](MdpState s, MdpAction x) { return small_game_keeps(model, s, x); });
      return a;
    };
    const std::uint64_t eval_seed = derive_seed(seed, k, 0);
    {
      MdpEnv e(env);
      auto agent = fresh_agent();
      scratch[k] = play_small_game(e, *agent, episodes, eval_seed);
    }
    {
      MdpEnv e(env);
      auto agent = fresh_agent();
      play_small_game(e, *agent, pretrain, derive_seed(seed, k, 1));
      MdpEnv e2(env);
      pretrained[k] = play_small_game(e2, *agent, episodes, eval_seed);
    }
    std::lock_guard<std::mutex> lock(mutex);
    bar.update(++done);
  });
  bar.finish();

  // the mean success per episode over repeats, smoothed over `window` episodes
  auto curve = [&](const std::vector<SmallGameRun>& runs) {
    std::vector<double> mean(static_cast<std::size_t>(episodes), 0.0), smooth;
    for (const SmallGameRun& run : runs)
      for (int e = 0; e < episodes; ++e) mean[static_cast<std::size_t>(e)] += run.success[static_cast<std::size_t>(e)] / static_cast<double>(repeats);
    for (int e = 0; e < episodes; ++e) {
      const int lo = std::max(0, e - window + 1);
      double s = 0;
      for (int j = lo; j <= e; ++j) s += mean[static_cast<std::size_t>(j)];
      smooth.push_back(s / (e - lo + 1));
    }
    return smooth;
  };
  auto total = [&](const std::vector<SmallGameRun>& runs) {
    double s = 0;
    for (const SmallGameRun& run : runs)
      for (int x : run.success) s += x;
    return s / (static_cast<double>(repeats) * episodes);
  };
  const std::vector<double> cs = curve(scratch), cp = curve(pretrained);
  if (!args.optional_str("plot").empty()) {
    LineChart chart{"Fig. 7.8: the small game (attacker only), " + std::string(dribble_form_name(env.dribble)) + " dribble",
                    "episode", "success rate (moving, " + std::to_string(window) + " episodes)", {}, static_cast<double>(episodes), 0.0, {}};
    LineChart::Series a{"from scratch", {}, cs, {}, {}}, b{"after " + std::to_string(pretrain) + " episodes of pretraining", {}, cp, {}, {}};
    for (int e = 0; e < episodes; ++e) {
      a.x.push_back(e + 1);
      b.x.push_back(e + 1);
    }
    double top = 0.05;
    for (double v : cs) top = std::max(top, v);
    for (double v : cp) top = std::max(top, v);
    chart.y_max = std::min(1.0, 1.2 * top);
    chart.series = {a, b};
    draw_line_chart(chart, args.optional_str("plot"));
  }
  if (args.flag("json")) {
    std::cout << nlohmann::json{{"dribble", dribble_form_name(env.dribble)}, {"opponent", env.opponent}, {"episodes", episodes},
                                {"pretrain", pretrain}, {"repeats", repeats}, {"scratch_success", total(scratch)},
                                {"pretrained_success", total(pretrained)}, {"scratch_curve", cs}, {"pretrained_curve", cp}}
                     .dump(2)
              << "\n";
  } else {
    std::printf("small game (%s dribble) vs %s, %d repeats of %d episodes\n", dribble_form_name(env.dribble),
                env.opponent.c_str(), repeats, episodes);
    std::printf("  success rate from scratch: %.3f (last %d episodes %.3f)\n", total(scratch), window, cs.back());
    std::printf("  after %d pretraining episodes: %.3f (last %d episodes %.3f); thesis: about 0.3 after 60 episodes\n",
                pretrain, total(pretrained), window, cp.back());
  }
  return 0;
}

}  // namespace kicker::cli
