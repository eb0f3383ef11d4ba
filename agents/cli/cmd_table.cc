// kicker table show T: a table's provenance, counts per module, how much is
// well learned, and the policy and utilities by state name.
// kicker table map T S[:A]...: Fig. 7.6, where the learned transitions of
// state-action pairs go, drawn on the table.
// kicker iterate --table T: policy iteration offline to convergence
// ("Iterate Offline", thesis §6.3.5), with iterations and time.
#include <algorithm>
#include <cstdio>
#include <iostream>

#include "cli_args.h"
#include "commands.h"
#include "kicker/agents/adp/table_file.h"
#include "kicker/agents/training/trainer.h"
#include "kicker/env/games/plots.h"
#include "kicker/env/world/paths.h"

namespace kicker::cli {
namespace {

struct Loaded {
  TableData data;
  MdpModel model;
  AdpAgent agent;
  explicit Loaded(const std::string& file)
      : data(load_table(file)), model(data.form), agent(data.make_agent(model, 1)) {}
};

// rows of a module, and how many have reached its well-learned threshold
std::pair<int, int> well_learned(const AdpAgent& a, Module m) {
  return {a.table().module_rows(m), a.table().well_learned_rows(m, a.config().threshold(m))};
}

nlohmann::json modules_json(const AdpAgent& a) {
  nlohmann::json j;
  for (int i = 0; i < kNumModules; ++i) {
    Module m = static_cast<Module>(i);
    auto [rows, learned] = well_learned(a, m);
    j[module_name(m)] = {{"transitions", a.table().module_total(m)},
                         {"state_action_pairs", rows},
                         {"well_learned", learned},
                         {"threshold", a.config().threshold(m)}};
  }
  return j;
}

// Fig. 7.5: utilities drawn on the table — the KickImmediatelyStart states
// (a rolling ball a rod just gained) and the DribbleStart states (the
// kick-able band's KickableStill, the lock bands' Lock states); the
// opponent states' utilities in the title. Colour: (U + 1) / 2.
void plot_utilities(const Loaded& t, const std::filesystem::path& png) {
  TableConfig table = TableConfig::load(data_path("configs/table.json"));
  auto entry = [&](RodRole rod, Region region, Band band, MdpState s) {
    char label[16];
    std::snprintf(label, sizeof label, "%.2f", t.agent.utility(s));
    return RegionMap::Entry{RegionCell{rod, region, band}, (t.agent.utility(s) + 1) / 2, label};
  };
  RegionMap rolling{"(a) KickImmediatelyStart: a rolling ball just gained", {}, std::nullopt, 1.0};
  RegionMap dribble{"(b) DribbleStart: locked (lock bands), still (kick-able band)", {}, std::nullopt, 1.0};
  for (MdpState s : states_of(StateSet::KickImmediatelyStart)) {
    const StateInfo& i = state_info(s);
    for (Band b : {Band::NegativeLock, Band::Kickable, Band::PositiveLock})
      rolling.cells.push_back(entry(*i.rod, *i.region, b, s));
  }
  for (MdpState s : states_of(StateSet::DribbleStart)) {
    const StateInfo& i = state_info(s);
    if (i.kind == StateKind::NegativeLock) dribble.cells.push_back(entry(*i.rod, *i.region, Band::NegativeLock, s));
    if (i.kind == StateKind::PositiveLock) dribble.cells.push_back(entry(*i.rod, *i.region, Band::PositiveLock, s));
    if (i.kind == StateKind::KickableStill) dribble.cells.push_back(entry(*i.rod, *i.region, Band::Kickable, s));
  }
  char title[200];
  std::snprintf(title, sizeof title, "Utilities (Fig. 7.5): OpponentDefender %.2f, OpponentMidfield %.2f, OpponentAttacker %.2f",
                t.agent.utility(*state_from_name("OpponentDefender")), t.agent.utility(*state_from_name("OpponentMidfield")),
                t.agent.utility(*state_from_name("OpponentAttacker")));
  draw_region_maps(table, {rolling, dribble}, title, png);
}

// the cell a next state is drawn in: the band of a lock or still state, the
// kick-able band for a rolling or slow ball; none for opponents and goals
std::optional<RegionCell> cell_of(MdpState s) {
  const StateInfo& i = state_info(s);
  if (i.team != Team::Robot || !i.rod || !i.region) return std::nullopt;
  switch (i.kind) {
    case StateKind::NegativeLock:
    case StateKind::NegativeLockStill: return RegionCell{*i.rod, *i.region, Band::NegativeLock};
    case StateKind::PositiveLock:
    case StateKind::PositiveLockStill: return RegionCell{*i.rod, *i.region, Band::PositiveLock};
    default: return RegionCell{*i.rod, *i.region, Band::Kickable};
  }
}

// the states a panel names in its title, briefly
const char* short_name(MdpState s) {
  if (s == kOpponentGoal) return "goal";
  if (s == kOwnGoal) return "own goal";
  if (s == *state_from_name("OpponentDefender")) return "opp. D";
  if (s == *state_from_name("OpponentMidfield")) return "opp. M";
  return "opp. A";
}

// "S" or "S:A" (A: an action name; without it the pair tried most)
std::pair<MdpState, int> parse_pair(const Loaded& t, const std::string& spec) {
  const std::size_t colon = spec.find(':');
  const std::string sn = spec.substr(0, colon);
  std::optional<MdpState> s = state_from_name(sn);
  if (!s) throw UsageError("kicker table map: '" + sn + "' is not a state name");
  const TransitionTable& table = t.agent.table();
  if (table.row_count(*s) == 0) throw UsageError("kicker table map: " + sn + " has no actions (a goal state)");
  if (colon == std::string::npos) {
    int best = table.first_row(*s);
    for (int r = best; r < table.first_row(*s) + table.row_count(*s); ++r)
      if (table.row_total(r) > table.row_total(best)) best = r;
    return {*s, best};
  }
  const std::string an = spec.substr(colon + 1);
  std::optional<MdpAction> a = t.model.action_from_name(an);
  std::optional<int> row = a ? t.model.row(*s, *a) : std::nullopt;
  if (!row) throw UsageError("kicker table map: '" + an + "' is not an action of " + sn);
  return {*s, *row};
}

}  // namespace

// kicker table map T S[:A]... [--plot F.png] [--json]: Fig. 7.6
int table_map(int argc, char** argv) {
  if (argc < 1) throw UsageError("kicker table map: give a table and one or more STATE[:ACTION]");
  const std::string file = argv[0];
  std::vector<std::string> specs;
  int k = 1;
  while (k < argc && std::string(argv[k]).rfind("--", 0) != 0) specs.push_back(argv[k++]);
  CliArgs args("table map",
               "Fig. 7.6: the learned transitions of state-action pairs (STATE or STATE:ACTION; without an\n"
               "action the pair tried most), as counts and probabilities, drawn on the table.",
               {{"plot", "F.png", "draw one panel per pair (at most 4 side by side or 2 x 2)", ""},
                {"json", "", "print as JSON", ""}});
  if (!args.parse(argc - k, argv + k)) {
    std::cout << args.help();
    return 0;
  }
  if (specs.empty()) throw UsageError("kicker table map: give one or more STATE[:ACTION]");
  Loaded t(file);
  const TransitionTable& table = t.agent.table();
  std::vector<RegionMap> panels;
  nlohmann::json out = nlohmann::json::array();
  const char letter[] = "abcdefghijklmnopqrstuvwxyz";
  for (std::size_t p = 0; p < specs.size(); ++p) {
    auto [s, row] = parse_pair(t, specs[p]);
    const std::string pair = std::string(state_name(s)) + " / " + std::string(t.model.action_name(table.row_action(row)));
    const std::int64_t total = table.row_total(row);
    std::span<const MdpState> ends = t.model.row_end_states(row);
    std::span<const std::int64_t> counts = table.row_counts(row);
    std::printf("%s: %lld transitions\n", pair.c_str(), static_cast<long long>(total));
    // the cells' probabilities (summed over the states drawn in a cell), the rest named
    std::vector<std::pair<RegionCell, double>> cells;
    std::string elsewhere;
    nlohmann::json next = nlohmann::json::object();
    for (std::size_t e = 0; e < ends.size(); ++e) {
      if (counts[e] == 0) continue;
      const double prob = static_cast<double>(counts[e]) / static_cast<double>(total);
      std::printf("  %-32s %6lld  %5.1f %%\n", std::string(state_name(ends[e])).c_str(), static_cast<long long>(counts[e]),
                  100 * prob);
      next[std::string(state_name(ends[e]))] = {{"count", counts[e]}, {"probability", prob}};
      if (std::optional<RegionCell> c = cell_of(ends[e])) {
        auto it = std::find_if(cells.begin(), cells.end(), [&](const auto& x) { return x.first == *c; });
        if (it == cells.end()) cells.emplace_back(*c, prob);
        else it->second += prob;
      } else {
        char part[64];
        std::snprintf(part, sizeof part, "%s%s %.0f%%", elsewhere.empty() ? "" : ", ", short_name(ends[e]), 100 * prob);
        elsewhere += part;
      }
    }
    out.push_back({{"state", std::string(state_name(s))},
                   {"action", std::string(t.model.action_name(table.row_action(row)))},
                   {"transitions", total},
                   {"next", next}});
    RegionMap m{std::string("(") + letter[p % 26] + ") " + pair + " (" + std::to_string(total) + ")" +
                    (elsewhere.empty() ? "" : ": " + elsewhere),
                {}, cell_of(s), 1.0};
    for (const auto& [c, prob] : cells) {
      char label[16];
      std::snprintf(label, sizeof label, "%.0f%%", 100 * prob);
      m.cells.push_back({c, prob, prob >= 0.005 ? label : ""});
    }
    panels.push_back(std::move(m));
  }
  if (args.flag("json")) std::cout << out.dump(2) << "\n";
  if (!args.optional_str("plot").empty()) {
    TableConfig tc = TableConfig::load(data_path("configs/table.json"));
    draw_region_maps(tc, panels,
                     "Transitions (Fig. 7.6), " + std::filesystem::path(file).filename().string() +
                         ": where the ball went (lock, still and rolling balls by band; opp. D/M/A: opponent rods)",
                     args.optional_str("plot"));
  }
  return 0;
}

// kicker table curve T... --plot F.png: Fig. 7.7 from the tables' training
// curves (the fraction of Dribble pairs well learned vs dribbles recorded)
int table_curve(int argc, char** argv) {
  std::vector<std::string> files;
  int k = 0;
  while (k < argc && std::string(argv[k]).rfind("--", 0) != 0) files.push_back(argv[k++]);
  CliArgs args("table curve", "Fig. 7.7: well-learned Dribble pairs vs dribbles, from tables written by kicker train.",
               {{"plot", "F.png", "the chart", ""}});
  if (!args.parse(argc - k, argv + k)) {
    std::cout << args.help();
    return 0;
  }
  if (files.empty()) throw UsageError("kicker table curve: give one or more tables");
  LineChart chart{"Fig. 7.7: well-learned Dribble state-action pairs", "Dribble transitions recorded",
                  "fraction well learned", {}, 1.0, 1.0, {}};
  for (const std::string& f : files) {
    TableData d = load_table(f);
    auto it = d.info.find("curve.dribble");
    if (it == d.info.end()) throw UsageError(f + ": no training curve (not written by kicker train)");
    LineChart::Series ser{std::string(dribble_form_name(d.form)) + " (N_e " + std::to_string(d.config.threshold(Module::Dribble)) + ")", {0}, {0}, {}, {}};
    for (const Trainer::CurvePoint& p : parse_curve(it->second)) {
      ser.x.push_back(static_cast<double>(p.dribbles));
      ser.y.push_back(p.well_learned);
      std::printf("%s %lld %.4f\n", f.c_str(), static_cast<long long>(p.dribbles), p.well_learned);
      chart.x_max = std::max(chart.x_max, static_cast<double>(p.dribbles));
    }
    chart.series.push_back(std::move(ser));
  }
  double top = 0;
  for (const auto& ser : chart.series)
    for (double y : ser.y) top = std::max(top, y);
  chart.y_max = std::max(0.05, std::min(1.0, top * 1.2));
  if (!args.optional_str("plot").empty()) draw_line_chart(chart, args.optional_str("plot"));
  return 0;
}

int cmd_table(int argc, char** argv) {
  if (argc >= 1 && std::string(argv[0]) == "curve") return table_curve(argc - 1, argv + 1);
  if (argc >= 1 && std::string(argv[0]) == "map") return table_map(argc - 1, argv + 1);
  if (argc < 2 || std::string(argv[0]) != "show") {
    std::cout << "usage: kicker table show FILE [--json] [--plot F.png]\n"
                 "       kicker table curve FILE... [--plot F.png]   (Fig. 7.7 from training curves)\n"
                 "       kicker table map FILE STATE[:ACTION]... [--plot F.png] [--json]   (Fig. 7.6: transitions)\n\nPrint a table's provenance, counts per module, the\n"
                 "well-learned state-action pairs and the converged policy and utilities by state name;\n"
                 "--plot draws the utilities on the table (thesis Fig. 7.5).\n";
    return argc >= 1 && (std::string(argv[0]) == "--help" || std::string(argv[0]) == "-h") ? 0 : 2;
  }
  const std::string file = argv[1];
  CliArgs args("table show", "Print a table.",
               {{"json", "", "print as JSON", ""}, {"plot", "F.png", "draw the utilities on the table (Fig. 7.5)", ""}});
  if (!args.parse(argc - 2, argv + 2)) {
    std::cout << args.help();
    return 0;
  }
  Loaded t(file);
  SolveStats st = t.agent.iterate_offline();
  if (!args.optional_str("plot").empty()) plot_utilities(t, args.optional_str("plot"));
  if (args.flag("json")) {
    nlohmann::json j = {{"table", file}, {"dribble", dribble_form_name(t.data.form)}, {"info", t.data.info},
                        {"config", t.data.config.to_json()}, {"modules", modules_json(t.agent)}};
    for (MdpState s : all_states()) {
      auto a = t.agent.policy(s);
      j["policy"][std::string(state_name(s))] = {{"action", a ? std::string(t.model.action_name(*a)) : "-"},
                                                 {"utility", t.agent.utility(s)}};
    }
    j["iteration"] = {{"steps", st.iterations}, {"sweeps", st.sweeps}, {"seconds", st.seconds}};
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::printf("%s: %s dribble, %s weighting, gamma %.3f\n", file.c_str(), dribble_form_name(t.data.form),
              weighting_name(t.data.config.weighting), t.data.config.gamma);
  for (const auto& [k, v] : t.data.info) std::printf("  %-32s %s\n", k.c_str(), v.c_str());
  std::printf("\n  module            transitions  pairs  well learned (N_e)\n");
  for (int i = 0; i < kNumModules; ++i) {
    Module m = static_cast<Module>(i);
    auto [rows, learned] = well_learned(t.agent, m);
    std::printf("  %-16s %12lld %6d  %6d (%d)\n", module_name(m), static_cast<long long>(t.agent.table().module_total(m)),
                rows, learned, t.agent.config().threshold(m));
  }
  std::printf("\n  policy (converged: %d steps, %lld sweeps, %.3f ms)\n", st.iterations,
              static_cast<long long>(st.sweeps), st.seconds * 1e3);
  std::printf("  %-30s %-52s %9s\n", "state", "action", "utility");
  for (MdpState s : all_states()) {
    auto a = t.agent.policy(s);
    std::printf("  %-30s %-52s %9.4f\n", std::string(state_name(s)).c_str(),
                a ? std::string(t.model.action_name(*a)).c_str() : "-", t.agent.utility(s));
  }
  return 0;
}

int cmd_iterate(int argc, char** argv) {
  CliArgs args("iterate",
               "Iterate Offline (thesis §6.3.5): policy iteration on a table to convergence; prints the\n"
               "improvement steps, evaluation sweeps and time. --save writes the policy into the table.",
               {{"table", "FILE", "the table", ""},
                {"save", "", "write the table back (atomically) with the converged policy", ""},
                {"json", "", "print as JSON", ""}});
  if (!args.parse(argc, argv)) {
    std::cout << args.help();
    return 0;
  }
  const std::string file = args.str("table");
  if (file.empty()) throw UsageError("kicker iterate: --table FILE is required");
  Loaded t(file);
  SolveStats st = t.agent.iterate_offline();
  if (args.flag("save")) save_table(file, t.data, &t.agent);
  if (args.flag("json")) {
    std::cout << nlohmann::json{{"table", file},
                                {"steps", st.iterations},
                                {"sweeps", st.sweeps},
                                {"seconds", st.seconds},
                                {"converged", st.converged},
                                {"nonzeros", t.agent.normalized().nonzeros()}}
                     .dump(2)
              << "\n";
  } else {
    std::printf("%s: policy iteration %s in %d improvement steps, %lld evaluation sweeps, %.3f ms (%lld nonzero transitions)\n",
                file.c_str(), st.converged ? "converged" : "stopped at the iteration limit", st.iterations,
                static_cast<long long>(st.sweeps), st.seconds * 1e3,
                static_cast<long long>(t.agent.normalized().nonzeros()));
  }
  return 0;
}

}  // namespace kicker::cli
