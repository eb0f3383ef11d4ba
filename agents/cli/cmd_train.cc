// kicker train: pretrains the ADP agent's table in simulation against a
// scripted opponent (agents/training/trainer.h), with a progress bar,
// atomic checkpoints after every round, and --resume that continues a
// checkpoint bit for bit. Ctrl-C stops after the current round and saves.
#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>

#include "cli_args.h"
#include "commands.h"
#include "env_args.h"
#include "progress.h"
#include "kicker/agents/training/trainer.h"
#include "kicker/env/world/paths.h"

namespace kicker::cli {
namespace {

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }

}  // namespace

int cmd_train(int argc, char** argv) {
  CliArgs args("train",
               "Pretrain the ADP agent's transition table in simulation (thesis §5.3, §6.3). Envs play in\n"
               "lockstep rounds; the table is saved atomically after every round and at the end.",
               {{"opponent", "clear|centered|blocked|dynamic", "the scripted opponent", "blocked"},
                {"dribble", "combined|single|targetlist", "the Dribble form", "combined"},
                {"transitions", "N", "stop after the round that records N transitions", ""},
                {"sim-hours", "H", "stop after the round that reaches H simulated hours", ""},
                {"threads", "K", "threads", "2"},
                {"envs", "E", "envs played in lockstep (the table depends on seed and envs, not threads)", "8"},
                {"round-seconds", "T", "simulated seconds per env per round", "120"},
                {"players", "K", "a new scripted player per env and round, from K (0: the nominal player)", "0"},
                {"seed", "S", "random seed", "1"},
                {"out", "FILE", "the table to write", ""},
                {"resume", "FILE", "continue this checkpoint (same options)", ""},
                {"config", "FILE", "MdpEnv config", "configs/mdp_env.json"},
                {"adp", "FILE", "ADP agent config (not with --resume: the checkpoint's own)", "configs/adp.json"},
                {"json", "", "print the final totals as JSON", ""}});
  if (!args.parse(argc, argv)) {
    std::cout << args.help();
    return 0;
  }
  MdpEnvConfig env = mdp_env_from_args(args, "train", false);

  TrainOptions o;
  if (args.has("transitions") && !args.str("transitions").empty()) o.transitions = args.integer("transitions");
  if (args.has("sim-hours") && !args.str("sim-hours").empty()) o.sim_hours = args.number("sim-hours");
  if (o.transitions <= 0 && o.sim_hours <= 0) throw UsageError("kicker train: give --transitions N or --sim-hours H");
  o.threads = static_cast<int>(args.integer("threads"));
  o.envs = static_cast<int>(args.integer("envs"));
  o.round_seconds = args.number("round-seconds");
  o.players = static_cast<int>(args.integer("players"));
  o.seed = args.seed("seed");
  if (o.threads < 1 || o.envs < 1) throw UsageError("kicker train: --threads and --envs must be at least 1");
  std::string out = args.optional_str("out"), resume = args.optional_str("resume");
  if (out.empty()) out = resume;
  if (out.empty()) throw UsageError("kicker train: --out FILE is required");

  Trainer trainer(env, AdpConfig::load(data_path(args.str("adp"))), o);
  if (!resume.empty()) {
    trainer.resume(load_table(resume, env.dribble));
    std::fprintf(stderr, "resuming %s: %d rounds, %lld transitions, %.2f sim hours\n", resume.c_str(),
                 trainer.rounds(), static_cast<long long>(trainer.stats().total_transitions()),
                 trainer.stats().hours());
  }

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const bool by_transitions = o.transitions > 0;
  Progress bar("train vs " + env.opponent, by_transitions ? static_cast<double>(o.transitions) : o.sim_hours,
               by_transitions ? "transitions" : "sim h");
  auto report = [&](const Trainer& t) {
    const PlayStats& s = t.stats();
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
    return !g_stop.load();
  });
  bar.finish();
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
    std::cout << j.dump(2) << "\n";
  } else {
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
