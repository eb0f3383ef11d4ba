// kicker fidelity: how closely the simulated table plays like the real one —
// the action games on each rod, the ball's height in full play and Table
// 7.3 in the thesis's setting, each figure beside its target and the
// thesis's (agents/training/fidelity.h). It measures only; the exit code is
// 0 whether or not the targets are met.
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "cli_args.h"
#include "commands.h"
#include "progress.h"
#include "kicker/agents/training/fidelity_report.h"
#include "kicker/env/world/paths.h"

namespace kicker::cli {

namespace {
RodRole rod_from(const std::string& s) {
  for (int r = 0; r < kRodsPerTeam; ++r)
    if (s == rod_role_name(static_cast<RodRole>(r))) return static_cast<RodRole>(r);
  throw UsageError("kicker fidelity: --rod must be goalkeeper, defender, midfield or attacker, not '" + s + "'");
}

// one progress bar per part, on stderr
class PartProgress {
 public:
  void operator()(FidelityPart part, double done, double total) {
    if (!bar_ || part != part_) {
      if (bar_) bar_->finish();
      static const char* units[] = {"trials", "sim s", "goals"};
      bar_ = std::make_unique<Progress>(std::string("fidelity: ") + fidelity_part_name(part), total,
                                        units[static_cast<int>(part)]);
      part_ = part;
    }
    bar_->update(done);
  }
  void finish() {
    if (bar_) bar_->finish();
  }

 private:
  std::unique_ptr<Progress> bar_;
  FidelityPart part_ = FidelityPart::ActionGames;
};
}  // namespace

int cmd_fidelity(int argc, char** argv) {
  CliArgs args("fidelity",
               "Measure how closely the simulated table plays like the real one: the action games of\n"
               "thesis 6.2.2 on each rod (7.1), the ball's height in full play (random actions vs Blocked),\n"
               "and Table 7.3 in its setting (pass to the attacker, Clear opponent, figures per 10 goals). Each\n"
               "figure is printed beside its target (configs/fidelity.json) and the thesis's, met or missed.",
               {{"rod", "ROD", "action games on one rod: goalkeeper|defender|midfield|attacker", ""},
                {"all", "", "action games on all four rods (the default)", ""},
                {"trials", "N", "trials per action game and rod (LockFast: per speed class) (default: the fidelity config's)", ""},
                {"seed", "S", "random seed (same seed, same report)", "1"},
                {"minutes", "M", "ball height: simulated minutes of full play (default: the fidelity config's)", ""},
                {"goals", "G", "Table 7.3: play until the robot scores G, figures per 10 goals (default: the config's)", ""},
                {"combined-table", "T", "Table 7.3's Combined-Dribble table, learning on; 'scratch': one learning from scratch (default: the fidelity config's)", ""},
                {"single-table", "T", "Table 7.3's Single-Dribble table, likewise (default: the fidelity config's)", ""},
                {"threads", "K", "threads (results do not depend on them)", "2"},
                {"schedule", "S", "physics steps: adaptive|fine|coarse (default: the table config's)", ""},
                {"json", "", "print everything as JSON", ""},
                {"plot", "FILE.png", "draw measured against target per row", ""},
                {"config", "FILE", "MdpEnv config (table, world model, actions, Player)", "configs/mdp_env.json"},
                {"games", "FILE", "action game settings", "configs/games.json"},
                {"adp", "FILE", "ADP config of the tables learning from scratch", "configs/adp.json"},
                {"fidelity", "FILE", "the targets", "configs/fidelity.json"}});
  if (!args.parse(argc, argv)) {
    std::cout << args.help();
    return 0;
  }
  FidelityOptions o;
  const std::string rod = args.optional_str("rod");
  if (!rod.empty() && args.flag("all")) throw UsageError("kicker fidelity: give --rod R or --all, not both");
  if (!rod.empty()) o.rods = {rod_from(rod)};
  if (const std::string n = args.optional_str("trials"); !n.empty()) {
    const std::int64_t trials = args.integer("trials");
    if (trials < 1 || trials > 1000000) throw UsageError("kicker fidelity: --trials must be in [1, 1000000]");
    o.trials = static_cast<int>(trials);
  }
  o.seed = args.seed("seed");
  if (const std::string g = args.optional_str("goals"); !g.empty()) {
    const std::int64_t goals = args.integer("goals");
    if (goals < 1 || goals > 1000) throw UsageError("kicker fidelity: --goals must be in [1, 1000]");
    o.goals = static_cast<int>(goals);
  }
  const std::int64_t threads = args.integer("threads");
  if (threads < 1 || threads > 256) throw UsageError("kicker fidelity: --threads must be in [1, 256]");
  o.threads = static_cast<int>(threads);
  FidelityInputs in{MdpEnvConfig::load(data_path(args.str("config"))),
                    GameConfig::load(data_path(args.str("games"))),
                    AdpConfig::load(data_path(args.str("adp"))),
                    FidelityConfig::load(data_path(args.str("fidelity")))};
  o.minutes = in.targets.height_minutes;
  if (!args.optional_str("minutes").empty()) {
    o.minutes = args.number("minutes");
    if (!(o.minutes > 0) || o.minutes > 1e5) throw UsageError("kicker fidelity: --minutes must be in (0, 100000]");
  }
  // Table 7.3's tables: the option's, else the config's; "scratch" (or an
  // empty config entry) is a table learning from scratch
  auto table = [&](const char* option, const std::string& configured) -> std::filesystem::path {
    std::string t = args.optional_str(option);
    if (t.empty()) t = configured;
    if (t.empty() || t == "scratch") return {};
    return data_path(t);
  };
  o.combined_table = table("combined-table", in.targets.table73_combined_table);
  o.single_table = table("single-table", in.targets.table73_single_table);
  // the adaptive schedule is held to fine steps everywhere by running both
  if (const std::string sc = args.optional_str("schedule"); !sc.empty()) {
    const std::optional<TableConfig::Schedule> schedule = TableConfig::schedule_from_name(sc);
    if (!schedule) throw UsageError("kicker fidelity: --schedule must be adaptive, fine or coarse");
    in.env.sim.table.physics.schedule = *schedule;
  }

  PartProgress bar;
  FidelityReport report = run_fidelity(in, o, [&](FidelityPart p, double done, double total) { bar(p, done, total); });
  bar.finish();

  if (args.flag("json"))
    std::cout << fidelity_json(report).dump(2) << "\n";
  else
    std::cout << fidelity_text(report);
  if (const std::string png = args.optional_str("plot"); !png.empty()) {
    const std::filesystem::path file = png;
    if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
    plot_fidelity(report, file);
    if (!args.flag("json")) std::cout << "wrote " << png << "\n";
  }
  return 0;
}

}  // namespace kicker::cli
