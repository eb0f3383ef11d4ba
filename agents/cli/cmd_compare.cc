// kicker compare: eval results (kicker eval --json) side by side — a table
// of goals per simulated hour and Table 7.3's time and kicks to score 10,
// and a bar chart of goals for and against per hour (PNG).
#include <cstdio>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "cli_args.h"
#include "commands.h"
#include "kicker/env/games/plots.h"
#include "kicker/env/world/atomic_file.h"

namespace kicker::cli {

int cmd_compare(int argc, char** argv) {
  std::vector<std::string> files;
  int k = 0;
  while (k < argc && std::string(argv[k]).rfind("--", 0) != 0) files.push_back(argv[k++]);
  CliArgs args("compare",
               "Compare eval results: kicker compare A.json B.json ... [--plot F.png] [--markdown F.md]",
               {{"plot", "F.png", "bar chart of goals for and against per simulated hour", ""},
                {"markdown", "F.md", "write the table as Markdown", ""},
                {"title", "TEXT", "the chart's title", "goals per simulated hour"}});
  if (!args.parse(argc - k, argv + k)) {
    std::cout << args.help();
    return 0;
  }
  if (files.empty()) throw UsageError("kicker compare: give eval JSON files (kicker eval --json)");
  BarChart chart{args.str("title"), "", "goals per simulated hour", {}, "goals for", "goals against", 1.0};
  std::string md = "| selector | opponent | games | sim h | goals for / h | goals against / h | s to score 10 | kicks to score 10 |\n"
                   "|---|---|---|---|---|---|---|---|\n";
  for (const std::string& f : files) {
    std::ifstream in(f);
    if (!in) throw std::runtime_error(f + ": cannot open");
    nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    if (j.is_discarded() || !j.contains("goals_for_per_hour"))
      throw std::runtime_error(f + ": not the output of kicker eval --json");
    const double gf = j["goals_for_per_hour"], ga = j["goals_against_per_hour"];
    std::string who = j.value("selector", f);
    if (std::size_t slash = who.find_last_of('/'); slash != std::string::npos) who = who.substr(slash + 1);
    chart.bars.push_back({who, gf, std::to_string(j["goals_for"].get<int>()) + ":" + std::to_string(j["goals_against"].get<int>()), ga});
    chart.y_max = std::max(chart.y_max, 1.15 * std::max(gf, ga));
    char row[400];
    std::snprintf(row, sizeof row, "| %s | %s | %d | %.2f | %.1f | %.1f | %.0f | %.0f |\n", who.c_str(),
                  j.value("opponent", std::string("?")).c_str(), j["games"].get<int>(), j["sim_hours"].get<double>(), gf,
                  ga, j["seconds_to_score_10"].get<double>(), j["kicks_to_score_10"].get<double>());
    md += row;
  }
  std::cout << md;
  if (!args.optional_str("markdown").empty()) write_file_atomic(args.optional_str("markdown"), md);
  if (!args.optional_str("plot").empty()) draw_bar_chart(chart, args.optional_str("plot"));
  return 0;
}

}  // namespace kicker::cli
