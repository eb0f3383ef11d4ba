// kicker train: pretrains the ADP agent's table in simulation against a
// scripted opponent (agents/training/trainer.h), with a progress bar,
// atomic checkpoints after every round, and --resume that continues a
// checkpoint bit for bit. Ctrl-C stops after the current round and saves.
// --sweep first places the ball in every start state until each reachable
// state-action pair is well learned (agents/training/sweep.h), saves the
// table, and then the Trainer goes on from its counts. The sweep is not
// checkpointed within: --resume of a table whose sweep finished skips the
// sweep and continues its Trainer rounds bit for bit. Under `mpirun -n K`
// the rounds' envs play across the K ranks (distributed.h) and the table is
// the same bit for bit; the sweep runs on rank 0.
#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <random>

#include "cli_args.h"
#include "console_args.h"
#include "kicker/agents/console/sim_console.h"
#include "distributed.h"
#include "commands.h"
#include "env_args.h"
#include "progress.h"
#include "sweep_progress.h"
#include "kicker/agents/training/sweep.h"
#include "kicker/agents/training/trainer.h"
#include "kicker/agents/calibration/calibration_config.h"
#include "kicker/agents/calibration/randomize.h"
#include "kicker/env/world/config_overlay.h"
#include "kicker/env/world/paths.h"

namespace kicker::cli {
namespace {

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }

// the sweep (agents/training/sweep.h) with its progress bar: pairs well
// learned of those reachable; its table saved to `out` (what the Trainer
// then resumes)
SweepReport run_sweep(const CliArgs& args, const MdpEnvConfig& env, const TrainOptions& o, const std::string& out) {
  Sweep sweep = make_sweep(env, AdpConfig::load(data_path(args.str("adp"))), data_path(args.str("sweep-config")), o);
  run_sweep_with_progress(sweep, env.opponent, [] { return !g_stop.load(); });
  save_table(out, sweep.table(o));
  return sweep.report();
}

nlohmann::json sweep_json(const SweepReport& r, const MdpModel& model) {
  nlohmann::json j;
  j["placements"] = r.placements;
  j["decisions"] = r.decisions;
  j["sim_hours"] = r.stats.hours();
  j["transitions"] = r.stats.to_json()["transitions"];
  for (int m = 0; m < kNumModules; ++m) {
    const SweepReport::ModuleRows& rows = r.modules[static_cast<std::size_t>(m)];
    j["modules"][module_name(static_cast<Module>(m))] = {{"pairs", rows.rows},
                                                          {"reachable", rows.rows - rows.unreachable},
                                                          {"well_learned", rows.well_learned},
                                                          {"unreachable", rows.unreachable}};
  }
  j["unreachable"] = nlohmann::json::array();
  for (const UnreachablePair& u : r.unreachable)
    j["unreachable"].push_back(
        {{"state", state_name(u.state)}, {"action", model.action_name(u.action)}, {"reason", u.reason}});
  return j;
}

void print_sweep(const SweepReport& r, const MdpModel& model) {
  std::printf("sweep: %lld placements, %lld decisions, %.2f simulated hours, %lld transitions\n",
              static_cast<long long>(r.placements), static_cast<long long>(r.decisions), r.stats.hours(),
              static_cast<long long>(r.stats.total_transitions()));
  for (int m = 0; m < kNumModules; ++m) {
    const SweepReport::ModuleRows& rows = r.modules[static_cast<std::size_t>(m)];
    std::printf("  %-15s %5d pairs: %5d reachable (%d well learned), %d unreachable; %lld transitions\n",
                module_name(static_cast<Module>(m)), rows.rows, rows.rows - rows.unreachable, rows.well_learned,
                rows.unreachable, static_cast<long long>(r.stats.transitions[static_cast<std::size_t>(m)]));
  }
  for (const UnreachablePair& u : r.unreachable)
    std::printf("  unreachable: %s %s: %s\n", std::string(state_name(u.state)).c_str(),
                std::string(model.action_name(u.action)).c_str(), u.reason.c_str());
}

}  // namespace

int cmd_train(int argc, char** argv) {
  CliArgs args("train",
               "Pretrain the ADP agent's transition table in simulation (thesis §5.3, §6.3). Envs play in\n"
               "lockstep rounds; the table is saved atomically after every round and at the end.",
               {{"opponent", "clear|centered|blocked|dynamic", "the scripted opponent", "blocked"},
                {"dribble", "combined|single|targetlist", "the Dribble form", "combined"},
                {"transitions", "N", "stop after the round that records N transitions", ""},
                {"sim-hours", "H", "stop after the round that reaches H simulated hours", ""},
                {"threads", "K", "threads (per rank under mpirun)", "2"},
                {"envs", "E", "envs played in lockstep (the table depends on seed and envs, not threads)", "8"},
                {"round-seconds", "T", "simulated seconds per env per round", "120"},
                {"players", "K", "a new scripted player per env and round, from K (0: the nominal player)", "0"},
                {"seed", "S", "random seed", "1"},
                {"out", "FILE", "the table to write", ""},
                {"resume", "FILE", "continue this checkpoint (same options)", ""},
                {"config", "FILE", "MdpEnv config", "configs/mdp_env.json"},
                {"adp", "FILE", "ADP agent config (not with --resume: the checkpoint's own)", "configs/adp.json"},
                {"sweep", "", "first place the ball in every start state until every reachable pair is well learned", ""},
                {"sweep-config", "FILE", "the sweep's config", "configs/sweep.json"},
                {"randomize", "FILE", "an overlay of kicker fit: each env plays its own table drawn from the fitted values' uncertainty, and from another table's difference unless calibration.json randomize.across is \"fit\" (the Trainer's rounds; not the sweep)", ""},
                {"calibration", "FILE", "the calibration config (the draws' cut)", "configs/calibration.json"},
                {"json", "", "print the final totals as JSON", ""},
                console_option()});
  if (!args.parse(argc, argv)) {
    std::cout << args.help();
    return 0;
  }
  MdpEnvConfig env = mdp_env_from_args(args, "train", false);

  TrainOptions o;
  if (args.has("transitions") && !args.str("transitions").empty()) o.transitions = args.integer("transitions");
  if (args.has("sim-hours") && !args.str("sim-hours").empty()) o.sim_hours = args.number("sim-hours");
  const bool sweep = args.flag("sweep");
  if (o.transitions <= 0 && o.sim_hours <= 0 && !sweep)
    throw UsageError("kicker train: give --transitions N or --sim-hours H (or --sweep)");
  o.threads = static_cast<int>(args.integer("threads"));
  o.envs = static_cast<int>(args.integer("envs"));
  o.round_seconds = args.number("round-seconds");
  o.players = static_cast<int>(args.integer("players"));
  o.seed = args.seed("seed");
  if (o.threads < 1 || o.envs < 1) throw UsageError("kicker train: --threads and --envs must be at least 1");
  if (std::string f = args.optional_str("randomize"); !f.empty()) {
    // one table per env, drawn once, loaded here (the overlays are global)
    const ConfigOverlay fit = ConfigOverlay::load(f);
    const CalibrationConfig calibration = CalibrationConfig::load(data_path(args.str("calibration")));
    const std::vector<RandomizedParam> params = randomized_params(fit, calibration.randomize.across);
    std::mt19937_64 rng(o.seed);
    int drawn_tables = 0;
    for (int k = 0; k < o.envs; ++k)
      draw_accepted(fit, params, rng, calibration.randomize.cut_sigmas, calibration.randomize.floor,
                    calibration.randomize.attempts, [&](const ConfigOverlay& drawn) {
                      ++drawn_tables;
                      std::vector<ConfigOverlay> layers = active_overlays();
                      layers.push_back(drawn);
                      ScopedOverlays scope(layers);
                      o.env_configs.push_back(mdp_env_from_args(args, "train", false));
                    });
    std::cerr << "kicker train: " << o.envs << " envs, each its own table drawn from " << params.size()
              << " fitted values of " << f << " (" << drawn_tables - o.envs << " drawn tables refused by the configs)\n";
  }
  std::string out = args.optional_str("out"), resume = args.optional_str("resume");
  if (out.empty()) out = resume;
  if (out.empty()) throw UsageError("kicker train: --out FILE is required");

  // under mpirun: the rounds' envs across the ranks; rank 0 trains
  std::unique_ptr<Distributed> ranks = Distributed::join();
  if (ranks && ranks->rank() != 0) {
    ranks->serve_round_envs(env, o);
    return 0;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  Trainer trainer(env, AdpConfig::load(data_path(args.str("adp"))), o, ranks ? ranks->round_envs(env, o) : nullptr);
  // the console: progress and the table's utilities after every round
  std::unique_ptr<ConsoleServer> server = open_console(args, env.sim.table, trainer.model(), {"train", out, {"stop"}, false});
  std::unique_ptr<SimConsole> console;
  if (server) console = std::make_unique<SimConsole>(*server, sweep ? "sweep" : "train", o.sim_hours * 3600, o.transitions);
  std::optional<SweepReport> swept;
  if (!resume.empty()) {
    TableData checkpoint = load_table(resume, env.dribble);
    const bool has_sweep = checkpoint.info.count("sweep.complete") != 0;
    if (has_sweep != sweep)
      throw UsageError("kicker train: " + resume + (has_sweep ? " was pretrained with --sweep: add --sweep"
                                                              : " was not pretrained with --sweep: drop --sweep"));
    if (has_sweep && checkpoint.info.at("sweep.complete") != "1")
      throw UsageError("kicker train: the sweep of " + resume +
                       " was stopped before it finished (it is not resumable): run it again without --resume");
    trainer.resume(checkpoint);
    std::fprintf(stderr, "resuming %s: %d rounds, %lld transitions, %.2f sim hours\n", resume.c_str(),
                 trainer.rounds(), static_cast<long long>(trainer.stats().total_transitions()),
                 trainer.stats().hours());
  } else if (sweep) {
    swept = run_sweep(args, env, o, out);
    if (g_stop) {
      std::signal(SIGINT, SIG_DFL);
      std::signal(SIGTERM, SIG_DFL);
      std::fprintf(stderr, "sweep stopped: %s holds its counts so far (not resumable)\n", out.c_str());
      return 1;
    }
    trainer.resume(load_table(out, env.dribble));
  }

  if (!trainer.done()) {
    const bool by_transitions = o.transitions > 0;
    Progress bar("train vs " + env.opponent, by_transitions ? static_cast<double>(o.transitions) : o.sim_hours,
                 by_transitions ? "transitions" : "sim h");
    if (console) console->set_phase("train");
    auto report = [&](const Trainer& t) {
      const PlayStats& s = t.stats();
      if (console) console->progress(s.total_transitions(), 3600 * s.hours(), s.goals_for, s.goals_against, t.rounds(), &t.agent());
      char note[160];
      std::snprintf(note, sizeof note, "%.2f sim h, %lld transitions, goals %lld:%lld", s.hours(),
                    static_cast<long long>(s.total_transitions()), static_cast<long long>(s.goals_for),
                    static_cast<long long>(s.goals_against));
      bar.set_note(note);
      bar.update(by_transitions ? static_cast<double>(s.total_transitions()) : s.hours());
    };
    report(trainer);
    trainer.run([&](const Trainer& t) {
      save_table(out, t.table());  // the checkpoint
      report(t);
      if (console && !console->serve(&t.agent())) g_stop = true;  // "stop" from the console, as Ctrl-C
      return !g_stop.load();
    });
    bar.finish();
  }
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);

  // the final table, with its converged policy (planned afresh) for reading
  AdpAgent final_agent = trainer.agent();
  final_agent.reset_planner();
  SolveStats st = final_agent.iterate_offline();
  const TableData data = trainer.table();
  save_table(out, data, &final_agent);

  const PlayStats& s = trainer.stats();
  if (args.flag("json")) {
    nlohmann::json j = s.to_json();
    j["rounds"] = trainer.rounds();
    j["table"] = out;
    j["stopped"] = g_stop.load();
    if (swept) j["sweep"] = sweep_json(*swept, trainer.model());
    std::cout << j.dump(2) << "\n";
  } else {
    if (swept) print_sweep(*swept, trainer.model());
    std::printf("%s: %d rounds, %.2f simulated hours vs %s (%s dribble)%s\n", out.c_str(), trainer.rounds(),
                s.hours(), env.opponent.c_str(), dribble_form_name(env.dribble), g_stop ? " (stopped)" : "");
    std::printf("  transitions: %lld (Dribble %lld, KickImmediately %lld, DribbleKick %lld, Opponent %lld; %lld credited)\n",
                static_cast<long long>(s.total_transitions()),
                static_cast<long long>(s.transitions[static_cast<int>(Module::Dribble)]),
                static_cast<long long>(s.transitions[static_cast<int>(Module::KickImmediately)]),
                static_cast<long long>(s.transitions[static_cast<int>(Module::DribbleKick)]),
                static_cast<long long>(s.transitions[static_cast<int>(Module::Opponent)]),
                static_cast<long long>(s.credited));
    std::printf("  goals %lld for / %lld against (%.1f / %.1f per hour; %lld perceived goals overruled); policy iteration: %d steps, %lld sweeps, %.3f ms\n",
                static_cast<long long>(s.goals_for), static_cast<long long>(s.goals_against), s.goals_for_per_hour(),
                s.goals_against_per_hour(), static_cast<long long>(s.goals_overruled), st.iterations, static_cast<long long>(st.sweeps), st.seconds * 1e3);
  }
  return 0;
}

}  // namespace kicker::cli
