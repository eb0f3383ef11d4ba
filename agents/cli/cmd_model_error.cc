// kicker model-error: the planning tree's goal share against the planning
// simulator's mismatch with the table it plays (thesis §2.2: Tacke's
// planner beat the decision tree only while its simulator matched the
// game), from eval results (kicker eval --selector planner --model-error E
// --json), beside a baseline's (the decision tree's, same games and seeds):
// a table and a line chart with 95 % intervals (PNG).
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>

#include <nlohmann/json.hpp>

#include "cli_args.h"
#include "commands.h"
#include "kicker/agents/training/intervals.h"
#include "kicker/env/games/plots.h"

namespace kicker::cli {
namespace {

struct Share {
  std::int64_t goals_for = 0, goals = 0, games = 0;
  double share() const { return goals > 0 ? static_cast<double>(goals_for) / static_cast<double>(goals) : 0; }
  Interval interval() const { return wilson_interval(goals_for, goals); }
};

nlohmann::json read_eval(const std::string& f) {
  std::ifstream in(f);
  if (!in) throw std::runtime_error(f + ": cannot open");
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.contains("goals_for") || !j.contains("goals_against") || !j.contains("games"))
    throw std::runtime_error(f + ": not the output of kicker eval --json");
  return j;
}

Share share_of(const nlohmann::json& j) {
  Share s;
  s.goals_for = j["goals_for"].get<std::int64_t>();
  s.goals = s.goals_for + j["goals_against"].get<std::int64_t>();
  s.games = j["games"].get<std::int64_t>();
  return s;
}

}  // namespace

int cmd_model_error(int argc, char** argv) {
  std::vector<std::string> files;
  int k = 0;
  while (k < argc && std::string(argv[k]).rfind("--", 0) != 0) files.push_back(argv[k++]);
  CliArgs args("model-error",
               "The planner's goal share against its model error: kicker model-error P1.json P2.json ...\n"
               "--baseline DT.json [--plot F.png] (planner results of kicker eval --selector planner\n"
               "--model-error E --json; the baseline's from kicker eval --json on the same games)",
               {{"baseline", "FILE", "the baseline's eval result (the decision tree)", ""},
                {"plot", "F.png", "line chart of goal share against mismatch, 95 % intervals", ""},
                {"title", "TEXT", "the chart's title", "planning tree: goal share against model error"}});
  if (!args.parse(argc - k, argv + k)) {
    std::cout << args.help();
    return 0;
  }
  if (files.empty()) throw UsageError("kicker model-error: give planner eval JSON files");
  if (args.optional_str("baseline").empty()) throw UsageError("kicker model-error: give --baseline FILE");
  std::map<double, Share> planner;  // by mismatch
  std::string opponent;
  for (const std::string& f : files) {
    const nlohmann::json j = read_eval(f);
    if (!j.contains("planner") || !j["planner"].contains("model_error"))
      throw std::runtime_error(f + ": not a planner's eval (kicker eval --selector planner --json)");
    const double e = j["planner"]["model_error"].get<double>();
    if (planner.count(e)) throw std::runtime_error(f + ": a second result for model error " + std::to_string(e));
    planner[e] = share_of(j);
    opponent = j.value("opponent", "");
  }
  const Share base = share_of(read_eval(args.str("baseline")));

  std::printf("| model error | planner games | planner goal share (95 %%) | baseline goal share (95 %%) |\n|---|---|---|---|\n");
  LineChart chart;
  chart.title = args.str("title") + (opponent.empty() ? "" : " (vs " + opponent + ")");
  chart.x_label = "model error (fraction)";
  chart.y_label = "goal share";
  LineChart::Series p{"planning tree", {}, {}, {}, {}}, b{"decision tree", {}, {}, {}, {}};
  const Interval bi = base.interval();
  for (const auto& [e, s] : planner) {
    const Interval i = s.interval();
    std::printf("| %.2f | %lld | %.3f [%.3f, %.3f] | %.3f [%.3f, %.3f] |\n", e, static_cast<long long>(s.games), s.share(),
                i.lo, i.hi, base.share(), bi.lo, bi.hi);
    p.x.push_back(e);
    p.y.push_back(s.share());
    p.lo.push_back(i.lo);
    p.hi.push_back(i.hi);
    b.x.push_back(e);
    b.y.push_back(base.share());
    b.lo.push_back(bi.lo);
    b.hi.push_back(bi.hi);
  }
  chart.series = {p, b};
  chart.x_max = std::max(0.1, planner.rbegin()->first * 1.1);
  chart.y_max = 1.0;
  if (std::string png = args.optional_str("plot"); !png.empty()) {
    draw_line_chart(chart, png);
    std::printf("wrote %s\n", png.c_str());
  }
  return 0;
}

}  // namespace kicker::cli
