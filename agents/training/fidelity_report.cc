#include "kicker/agents/training/fidelity_report.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "kicker/env/games/plots.h"
#include "kicker/env/sim/image.h"

namespace kicker {

namespace {

std::string fmt(const char* f, double v) {
  char buf[128];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string rods_text(const std::vector<RodRole>& rods) {
  std::string s;
  for (RodRole r : rods) s += (s.empty() ? "" : ", ") + std::string(rod_role_name(r));
  return s;
}

// the heading of each part
std::string heading(const FidelityReport& rep, const std::string& part) {
  const FidelityConfig& c = rep.config;
  std::ostringstream h;
  if (part == fidelity_part_name(FidelityPart::ActionGames)) {
    h << "Action games (thesis 6.2.2, 7.1; " << rep.options.trials << " trials per game, LockFast's in each speed class, on the "
      << rods_text(rep.options.rods) << "; within-targets: the defender +-" << fmt("%.0f", 100 * c.defender_tolerance)
      << " points of the thesis, other rods +-" << fmt("%.0f", 100 * c.other_rods_tolerance) << ")";
  } else if (part == fidelity_part_name(FidelityPart::BallHeight)) {
    h << "Ball height in full play (random legal actions vs " << c.height_opponent << ", "
      << fmt("%.1f", rep.height.seconds / 60) << " simulated minutes, " << rep.height.cycles << " cycles over "
      << c.height_envs << " envs; the true ball centre)";
  } else {
    h << "Table 7.3 (ball passed from the opponent attacker to the robot's attacker, " << c.table73_opponent
      << " opponent, games until the robot scores " << rep.goals << "; within a factor "
      << fmt("%g", c.factor) << " of the thesis; live play: a dead ball's wait to be served again left out)";
  }
  return h.str();
}

std::string pad(const std::string& s, std::size_t w) { return s.size() >= w ? s + " " : s + std::string(w - s.size(), ' '); }

}  // namespace

std::string fidelity_text(const FidelityReport& rep) {
  std::ostringstream out;
  out << "kicker fidelity: seed " << rep.options.seed << "\n";
  std::string part;
  for (const FidelityRow& r : rep.rows) {
    if (r.part != part) {
      part = r.part;
      out << "\n" << heading(rep, part) << "\n";
      if (part == fidelity_part_name(FidelityPart::Table73))
        for (const Table73Run& run : rep.table73)
          out << "  " << pad(run.name + ":", 18) << run.source << "; games " << run.stats.games << ", goals "
              << run.stats.goals_for << ":" << run.stats.goals_against << ", " << fmt("%.0f", run.stats.sim_seconds)
              << " s of play (" << fmt("%.0f", run.stats.dead_seconds)
              << " s of them dead balls waiting to be served again), kicks " << run.stats.kicks << "\n";
      out << "  " << pad("", 18) << pad("", 30) << pad("measured", 26) << pad("target", 20) << pad("thesis", 9)
          << "met?\n";
    }
    out << "  " << pad(r.group, 18) << pad(r.name, 30) << pad(r.measured_text(), 26) << pad(r.target_string(), 20)
        << pad(r.thesis_string(), 9) << verdict_name(r.verdict) << "\n";
    if (!r.ruled_out.empty()) out << "  " << pad("", 18) << "  " << r.ruled_out << "\n";
  }
  const TargetCount n = rep.count();
  out << "\n" << n.met << " of " << n.targets << " targets met";
  if (n.ruled_out > 0)
    out << " (" << n.ruled_out << " of them where the rod's geometry rules the thesis's game out, as noted)";
  out << "\n";
  return out.str();
}

nlohmann::json fidelity_json(const FidelityReport& rep) {
  const TargetCount n = rep.count();
  nlohmann::json j;
  j["seed"] = rep.options.seed;
  j["trials"] = rep.options.trials;
  j["minutes"] = rep.options.minutes;
  j["goals"] = rep.goals;
  for (RodRole r : rep.options.rods) j["rods"].push_back(rod_role_name(r));
  j["rows"] = nlohmann::json::array();
  for (const FidelityRow& r : rep.rows) j["rows"].push_back(r.to_json());
  j["targets_met"] = n.met;
  j["targets"] = n.targets;
  j["targets_ruled_out"] = n.ruled_out;
  j["action_games"] = nlohmann::json::array();
  for (const GameResult& g : rep.games) j["action_games"].push_back(g.to_json());
  j["ball_height"] = rep.height.to_json();
  j["ball_height"]["opponent"] = rep.config.height_opponent;
  j["ball_height"]["envs"] = rep.config.height_envs;
  j["table_7_3"] = nlohmann::json::array();
  for (const Table73Run& run : rep.table73) j["table_7_3"].push_back(run.to_json());
  return j;
}

// ---- the chart ------------------------------------------------------------------

namespace {

// a short label under a bar
std::string short_label(const FidelityRow& r) {
  std::string s = r.name;
  auto replace = [&](const std::string& a, const std::string& b) {
    if (std::size_t p = s.find(a); p != std::string::npos) s.replace(p, a.size(), b);
  };
  replace("lockfast ", "lock ");
  replace(" m/s", "");
  replace("passparallel", "parallel");
  replace("passshortback", "shortback");
  replace("passlongback", "longback");
  replace("kickslow ", "slow ");
  replace("kickfast ", "fast ");
  replace("left: to the left", "L in");
  replace("left: to the right", "L wrong");
  replace("right: to the right", "R in");
  replace("right: to the left", "R wrong");
  replace("cycles above", ">");
  replace("flights above", "flights >");
  replace(" or out of play", "/out");
  replace("perceived goals overruled", "overruled");
  replace("seconds to score 10", "s");
  replace(" to score 10", "");
  return s;
}

// Table 7.3's selectors, shortened under a bar
std::string short_group(const std::string& g) {
  if (g == "decision tree") return "tree";
  if (std::size_t p = g.find_first_of(" -"); p != std::string::npos) return g.substr(0, p);
  return g;
}

// the value the target is drawn at: its bound, or the thesis's figure
double target_mark(const Target& t) { return t.value; }

Image panel(const std::string& title, const std::vector<BarChart::Bar>& bars, double y_max,
            const std::string& y_label, const std::string& reference_legend) {
  BarChart chart;
  chart.title = title;
  chart.y_label = y_label;
  chart.bars = bars;
  chart.y_max = y_max;
  chart.value_legend = "measured";
  chart.reference_legend = reference_legend;
  return render_bar_chart(chart, 900, 380);
}

void blit(Image& dst, const Image& src, int x0, int y0) {
  for (int y = 0; y < src.height && y0 + y < dst.height; ++y)
    std::copy_n(src.rgb.data() + static_cast<std::size_t>(y) * src.width * 3,
                static_cast<std::size_t>(std::min(src.width, dst.width - x0)) * 3,
                dst.rgb.data() + (static_cast<std::size_t>(y0 + y) * dst.width + x0) * 3);
}

}  // namespace

void plot_fidelity(const FidelityReport& rep, const std::filesystem::path& png) {
  std::vector<Image> panels;
  const std::string met_mark = " ok", missed_mark = " x";
  const std::string geometry_mark = " geometry";
  auto mark = [&](const FidelityRow& r) {
    return r.verdict == Verdict::Met ? met_mark : r.verdict == Verdict::RuledOut ? geometry_mark : missed_mark;
  };
  // one panel per rod: rates against their targets
  for (RodRole rod : rep.options.rods) {
    std::vector<BarChart::Bar> bars;
    for (const FidelityRow& r : rep.rows) {
      if (r.part != fidelity_part_name(FidelityPart::ActionGames) || r.group != rod_role_name(rod)) continue;
      if (r.verdict == Verdict::NoTarget) continue;
      std::string note = r.measured ? format_value(*r.measured, r.unit) + mark(r) : "n/a";
      bars.push_back({short_label(r), r.measured.value_or(0), note, target_mark(r.target)});
    }
    panels.push_back(panel(std::string(rod_role_name(rod)) + ": action games", bars, 1.0, "rate",
                           "target (bound; thesis for +-)"));
  }
  // the ball height and Table 7.3: measured as a multiple of the limit or of the thesis
  {
    std::vector<BarChart::Bar> bars;
    double top = 2;
    for (const FidelityRow& r : rep.rows) {
      if (r.part != fidelity_part_name(FidelityPart::BallHeight) || r.verdict == Verdict::NoTarget) continue;
      double v = r.measured && r.target.value > 0 ? *r.measured / r.target.value : 0;
      top = std::max(top, std::min(v, 20.0));
      std::string note = r.measured ? format_value(*r.measured, r.unit) + mark(r) : "n/a";
      bars.push_back({short_label(r), v, note, 1.0});
    }
    panels.push_back(panel("ball height in full play: measured / limit", bars, top * 1.1, "x limit", "limit"));
  }
  {
    std::vector<BarChart::Bar> bars;
    double top = 2 * rep.config.factor;
    for (const FidelityRow& r : rep.rows) {
      if (r.part != fidelity_part_name(FidelityPart::Table73)) continue;
      double v = r.measured && r.target.value > 0 ? *r.measured / r.target.value : 0;
      top = std::max(top, std::min(v, 10.0));
      std::string note = r.measured ? format_value(*r.measured, r.unit) + mark(r) : "n/a";
      bars.push_back({short_group(r.group) + " " + short_label(r), v, note, 1.0});
    }
    panels.push_back(panel("Table 7.3: measured / thesis (target " + fmt("%g", 1 / rep.config.factor) + "-" +
                               fmt("%g", rep.config.factor) + ")",
                           bars, top * 1.1, "x thesis", "thesis"));
  }
  // two panels a row
  const int w = panels.front().width, h = panels.front().height;
  const int rows = static_cast<int>((panels.size() + 1) / 2);
  Image out;
  out.width = 2 * w;
  out.height = rows * h;
  out.rgb.assign(static_cast<std::size_t>(out.width) * out.height * 3, 255);
  for (std::size_t i = 0; i < panels.size(); ++i)
    blit(out, panels[i], static_cast<int>(i % 2) * w, static_cast<int>(i / 2) * h);
  write_png(out, png);
}

}  // namespace kicker
