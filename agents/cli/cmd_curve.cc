// kicker curve: the pretraining curve (agents/training/curve.h) — goal
// share and goals for and against per hour of a table after each amount of
// simulated pretraining, evaluated without learning, beside the untrained
// table (learning as it plays) and the decision tree, with 95 % intervals.
#include <cstdio>
#include <iostream>
#include <sstream>

#include "cli_args.h"
#include "commands.h"
#include "env_args.h"
#include "progress.h"
#include "sweep_progress.h"
#include "kicker/agents/adp/table_file.h"
#include "kicker/agents/training/curve.h"
#include "kicker/agents/training/intervals.h"
#include "kicker/agents/training/sweep.h"
#include "kicker/env/world/paths.h"

namespace kicker::cli {
namespace {

std::vector<double> parse_hours(const std::string& text) {
  std::vector<double> hours;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    double h = 0;
    try {
      h = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !(h >= 0))
      throw UsageError("kicker curve: --hours: '" + item + "' is not a number of hours (give e.g. 0,0.5,1,2)");
    hours.push_back(h);
  }
  if (hours.empty()) throw UsageError("kicker curve: --hours needs at least one value");
  for (std::size_t i = 1; i < hours.size(); ++i)
    if (!(hours[i] > hours[i - 1])) throw UsageError("kicker curve: --hours must be increasing");
  return hours;
}

}  // namespace

int cmd_curve(int argc, char** argv) {
  CliArgs args("curve",
               "The pretraining curve: a table pretrained against the opponent, evaluated without learning\n"
               "after each amount of simulated pretraining, beside the untrained table (learning as it\n"
               "plays) and KiRo's decision tree; goal share and goals per hour with 95% intervals.",
               {{"opponent", "clear|centered|blocked|dynamic", "the scripted opponent (pretraining and evaluation)", "blocked"},
                {"dribble", "combined|single|targetlist", "the Dribble form", "combined"},
                {"hours", "H,H,...", "simulated hours of pretraining, increasing (0: the untrained table)", "0,0.5,1,2,5,10,30"},
                {"eval-games", "N", "games of each evaluation", "100"},
                {"seed", "S", "the evaluations' seed (the pretraining's is --train-seed)", "2"},
                {"train-seed", "S", "the pretraining's seed", "1"},
                {"envs", "E", "envs of the pretraining", "8"},
                {"threads", "K", "threads", "2"},
                {"sweep", "", "before the pretraining, the sweep (kicker train --sweep): every reachable pair well learned", ""},
                {"sweep-config", "FILE", "the sweep's config", "configs/sweep.json"},
                {"no-baselines", "", "leave out the untrained table and the decision tree", ""},
                {"config", "FILE", "MdpEnv config", "configs/mdp_env.json"},
                {"adp", "FILE", "ADP agent config", "configs/adp.json"},
                {"out", "FILE", "save the table of the longest pretraining", ""},
                {"plot", "FILE.png", "draw the curve", ""},
                {"json", "", "print the results as JSON", ""}});
  if (!args.parse(argc, argv)) {
    std::cout << args.help();
    return 0;
  }
  MdpEnvConfig env = mdp_env_from_args(args, "curve", false);
  CurveOptions o;
  o.hours = parse_hours(args.str("hours"));
  o.train.envs = static_cast<int>(args.integer("envs"));
  o.train.threads = static_cast<int>(args.integer("threads"));
  o.train.seed = args.seed("train-seed");
  o.eval.games = static_cast<int>(args.integer("eval-games"));
  o.eval.seed = args.seed("seed");
  o.eval.threads = o.train.threads;
  o.baselines = !args.flag("no-baselines");
  if (o.eval.games < 1) throw UsageError("kicker curve: --eval-games must be at least 1");
  if (o.train.envs < 1 || o.train.threads < 1) throw UsageError("kicker curve: --envs and --threads must be at least 1");
  const AdpConfig adp = AdpConfig::load(data_path(args.str("adp")));

  std::optional<SweepReport> swept;
  if (args.flag("sweep"))
    o.before_training = [&](Trainer& trainer) {
      Sweep sweep = make_sweep(env, adp, data_path(args.str("sweep-config")), o.train);
      run_sweep_with_progress(sweep, env.opponent);
      trainer.resume(sweep.table(trainer.options()));
      swept = sweep.report();
    };

  std::string current;
  std::unique_ptr<Progress> bar;
  CurveResult r = run_curve(env, adp, o, [&](const std::string& phase, const std::string& label, double done, double total) {
    const std::string name = phase + " " + label;
    if (name != current) {
      if (bar) bar->finish();
      const bool train = phase == "train";
      bar = std::make_unique<Progress>((train ? "pretrain vs " : "evaluate vs ") + env.opponent + ": " + label, total,
                                       train ? "sim h" : "games");
      current = name;
    }
    bar->update(done);
  });
  if (bar) bar->finish();

  if (const std::string out = args.optional_str("out"); !out.empty()) {
    save_table(out, r.table);
  }
  if (const std::string plot = args.optional_str("plot"); !plot.empty())
    draw_line_chart(curve_chart(r, "vs " + env.opponent + " (" + dribble_form_name(env.dribble) + " dribble): goal share after pretraining"),
                    plot, 900, 520);
  if (args.flag("json")) {
    nlohmann::json j = curve_json(r);
    j["opponent"] = env.opponent;
    j["dribble"] = dribble_form_name(env.dribble);
    j["eval_games"] = o.eval.games;
    j["seed"] = o.eval.seed;
    j["train_seed"] = o.train.seed;
    j["envs"] = o.train.envs;
    if (swept) {
      j["sweep"] = {{"sim_hours", swept->stats.hours()},
                    {"transitions", swept->stats.total_transitions()},
                    {"reachable_pairs", swept->reachable()},
                    {"well_learned_pairs", swept->well_learned()},
                    {"complete", swept->complete}};
    }
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::printf("vs %s (%s dribble), %d games per evaluation (seed %llu), pretraining seed %llu on %d envs\n",
              env.opponent.c_str(), dribble_form_name(env.dribble), o.eval.games,
              static_cast<unsigned long long>(o.eval.seed), static_cast<unsigned long long>(o.train.seed), o.train.envs);
  std::printf("  %-22s %8s %9s  %-15s %-19s %-19s %s\n", "", "sim h", "goals", "share (95%)", "for/h (95%)",
              "against/h (95%)", "longest held, lost");
  auto row = [](const CurveResult::Point& p) {
    const PlayStats& s = p.stats;
    const Interval sh = wilson_interval(s.goals_for, s.goals_for + s.goals_against);
    const Interval gf = poisson_rate_interval(s.goals_for, s.hours());
    const Interval ga = poisson_rate_interval(s.goals_against, s.hours());
    std::printf("  %-22s %8.2f %4lld:%-4lld %4.1f%% [%2.0f-%2.0f] %5.1f [%4.1f-%4.1f] %5.1f [%4.1f-%4.1f]  %.1f s, %lld\n",
                p.label.c_str(), p.hours, static_cast<long long>(s.goals_for), static_cast<long long>(s.goals_against),
                100 * goal_share(s), 100 * sh.lo, 100 * sh.hi, s.goals_for_per_hour(), gf.lo, gf.hi,
                s.goals_against_per_hour(), ga.lo, ga.hi, s.longest_possession, static_cast<long long>(s.possession_lost));
  };
  if (swept)
    std::printf("  the sweep first: %.2f simulated hours, %lld transitions, %d of %d reachable pairs well learned (hours below: full games after it)\n",
                swept->stats.hours(), static_cast<long long>(swept->stats.total_transitions()), swept->well_learned(),
                swept->reachable());
  for (const CurveResult::Point& p : r.points) row(p);
  if (r.untrained) row(*r.untrained);
  if (r.decision_tree) row(*r.decision_tree);
  return 0;
}

}  // namespace kicker::cli
