#include "kicker/agents/training/fidelity.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>

#include "kicker/agents/adp/adp_agent.h"
#include "kicker/agents/adp/table_file.h"
#include "kicker/agents/baselines/clear_model.h"
#include "kicker/agents/baselines/decision_tree.h"
#include "kicker/agents/training/score_ten.h"
#include "kicker/agents/training/small_game.h"
#include "kicker/agents/training/trainer.h"
#include "kicker/env/gym/vector_env.h"
#include "kicker/env/world/config_error.h"

namespace kicker {

namespace {

constexpr double kEps = 1e-9;

std::string ratio(std::int64_t a, std::int64_t n) { return "(" + std::to_string(a) + "/" + std::to_string(n) + ")"; }

std::optional<double> rate(std::int64_t a, std::int64_t n) {
  if (n <= 0) return std::nullopt;
  return static_cast<double>(a) / static_cast<double>(n);
}

FidelityRow game_row(const GameResult& r, const std::string& what, const std::string& name) {
  FidelityRow row;
  row.part = fidelity_part_name(FidelityPart::ActionGames);
  row.group = rod_role_name(r.options.rod);
  row.name = name;
  row.key = row.group + "." + game_name(r.options.kind) + "." + what;
  row.unit = Unit::Fraction;
  return row;
}

// the rod's tolerance on a target the thesis measured on the defender
double tolerance(const FidelityConfig& c, RodRole rod) {
  return rod == RodRole::Defender ? c.defender_tolerance : c.other_rods_tolerance;
}

}  // namespace

const char* fidelity_part_name(FidelityPart p) {
  switch (p) {
    case FidelityPart::ActionGames: return "action games";
    case FidelityPart::BallHeight: return "ball height";
    case FidelityPart::Table73: return "table 7.3";
  }
  return "";
}

TargetCount FidelityReport::count() const {
  TargetCount c;
  for (const FidelityRow& r : rows) {
    if (r.verdict == Verdict::NoTarget) continue;
    ++c.targets;
    c.met += r.verdict == Verdict::Met || r.verdict == Verdict::RuledOut;
    c.ruled_out += r.verdict == Verdict::RuledOut;
  }
  return c;
}

nlohmann::json Table73Run::to_json() const {
  return {{"key", key},
          {"name", name},
          {"source", source},
          {"thesis", {{"seconds", thesis.seconds}, {"kicks", thesis.kicks}}},
          {"stats", stats.to_json()}};
}

void check_speed_classes(const FidelityConfig& c, const GameConfig& games) {
  auto is_bound = [&](double v) {
    return std::any_of(games.speed_classes.begin(), games.speed_classes.end(),
                       [&](double b) { return std::abs(b - v) < kEps; });
  };
  if (!is_bound(c.lockfast_slow_below))
    throw ConfigError(c.file.string() + ": key 'action_games.lockfast.slow_below': " +
                      std::to_string(c.lockfast_slow_below) + " m/s is not a bound of the games' speed_classes");
  if (!is_bound(c.lockfast_fast_above))
    throw ConfigError(c.file.string() + ": key 'action_games.lockfast.fast_above': " +
                      std::to_string(c.lockfast_fast_above) + " m/s is not a bound of the games' speed_classes");
}

// ---- rows ----------------------------------------------------------------------

std::vector<FidelityRow> action_game_rows(const GameResult& r, const FidelityConfig& c) {
  std::vector<FidelityRow> rows;
  const double tol = tolerance(c, r.options.rod);
  switch (r.options.kind) {
    case GameKind::LockFast: {
      // Fig. 7.1, by speed class: every lock below slow_below, rare above
      // fast_above; the other rods' bounds are wider by as much as their
      // tolerance is wider than the defender's
      const double slack = tol - c.defender_tolerance;
      for (std::size_t i = 0; i < r.speed_classes.size(); ++i) {
        const SpeedClassCount& s = r.speed_classes[i];
        std::string what = "class" + std::to_string(i);
        FidelityRow row;
        if (s.hi <= c.lockfast_slow_below + kEps) {
          row = game_row(r, "slow", "lockfast " + s.label);
          row.target = Target::at_least(c.lockfast_slow_min - slack);
          row.thesis = c.lockfast_slow_thesis;
        } else if (s.lo >= c.lockfast_fast_above - kEps) {
          row = game_row(r, "fast", "lockfast " + s.label);
          row.target = Target::at_most(c.lockfast_fast_max + slack);
          row.thesis_text = "rare";
        } else {
          row = game_row(r, what, "lockfast " + s.label);
        }
        row.measured = rate(s.successes, s.trials);
        row.detail = ratio(s.successes, s.trials);
        rows.push_back(row.judged());
      }
      break;
    }
    case GameKind::PassParallel:
    case GameKind::PassShortBack:
    case GameKind::PassLongBack: {
      const double thesis = r.options.kind == GameKind::PassParallel    ? c.passparallel_thesis
                            : r.options.kind == GameKind::PassShortBack ? c.passshortback_thesis
                                                                        : c.passlongback_thesis;
      FidelityRow row = game_row(r, "success", game_name(r.options.kind));
      row.measured = rate(r.successes, r.trials);
      row.detail = ratio(r.successes, r.trials);
      if (r.not_started) row.detail += ", " + std::to_string(r.not_started) + " not started";
      row.target = Target::within(thesis, tol);
      row.thesis = thesis;
      // the thesis's start out of the rod's reach: its game cannot be played
      // there (never on the defender, whose figures the thesis's are)
      if (r.moved_start && r.options.rod != RodRole::Defender) {
        char buf[200];
        std::snprintf(buf, sizeof buf, "the thesis's start, %s, lies beyond the rod's reach (y <= %.3f m): played from %s",
                      region_name(r.moved_start->wanted), r.reach_y, region_name(r.moved_start->played));
        row.ruled_out = buf;
        if (r.start_cell && r.start_cell->region != r.moved_start->played)
          row.ruled_out += std::string(", its locks landing in ") + region_name(r.start_cell->region) + " most often";
      }
      if (auto it = c.ruled_out.find(game_name(r.options.kind) + std::string("/") + rod_role_name(r.options.rod));
          it != c.ruled_out.end())
        row.ruled_out = it->second;
      rows.push_back(row.judged());
      break;
    }
    case GameKind::Touch: {
      // Table 7.1's two actions
      auto add = [&](const char* what, int ok, int failed, const std::array<int, 2>& thesis) {
        FidelityRow row = game_row(r, what, what);
        row.measured = rate(ok, ok + failed);
        row.detail = ratio(ok, ok + failed);
        const double t = static_cast<double>(thesis[0]) / (thesis[0] + thesis[1]);
        row.target = Target::within(t, tol);
        row.thesis = t;
        rows.push_back(row.judged());
      };
      add("touch", r.touch_success, r.touch_failure, c.touch_thesis);
      add("lockslow", r.lockslow_success, r.lockslow_failure, c.lockslow_thesis);
      break;
    }
    case GameKind::KickImmediately: {
      FidelityRow row = game_row(r, "kicked", "kickimmediately kicked");
      row.measured = rate(r.successes, r.trials);
      row.detail = ratio(r.successes, r.trials);
      rows.push_back(row.judged());
      break;
    }
    case GameKind::KickSlow:
    case GameKind::KickFast: {
      const std::string game = game_name(r.options.kind);
      for (const auto& [side, a] : {std::pair<std::string, AimedKicks>{"left", r.kick_left}, {"right", r.kick_right}}) {
        const std::string other = side == "left" ? "right" : "left";
        FidelityRow in = game_row(r, side + ".intended", game + " " + side + ": to the " + side);
        in.measured = rate(a.intended, a.kicks);
        in.detail = ratio(a.intended, a.kicks);
        in.target = Target::at_least(c.aimed_kick_min);
        rows.push_back(in.judged());
        // never towards the other side more often than forward
        FidelityRow wrong = game_row(r, side + ".wrong_side", game + " " + side + ": to the " + other);
        wrong.measured = rate(a.wrong_side, a.kicks);
        wrong.detail = ratio(a.wrong_side, a.kicks);
        if (a.kicks > 0) {
          const double forward = static_cast<double>(a.forward) / a.kicks;
          wrong.target = Target::at_most(forward);
          wrong.target_text = "<= forward " + format_value(forward, Unit::Fraction);
        } else {
          wrong.target = Target::at_most(0);
          wrong.target_text = "<= forward";
        }
        rows.push_back(wrong.judged());
      }
      break;
    }
  }
  return rows;
}

std::vector<FidelityRow> ball_height_rows(const BallHeightStats& s, const FidelityConfig& c) {
  std::vector<FidelityRow> rows;
  auto row = [&](const std::string& key, const std::string& name, Unit unit) {
    FidelityRow r;
    r.part = fidelity_part_name(FidelityPart::BallHeight);
    r.key = "ball_height." + key;
    r.name = name;
    r.unit = unit;
    return r;
  };
  auto metres = [](double h) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f m", h);
    return std::string(buf);
  };
  const bool played = s.cycles > 0;
  FidelityRow low = row("low_fraction", "cycles above " + metres(c.low_height), Unit::Fraction);
  if (played) low.measured = s.low_fraction();
  low.detail = ratio(s.cycles_above_low, s.cycles);
  low.target = Target::at_most(c.low_max_fraction);
  rows.push_back(low.judged());

  FidelityRow flights = row("flights_per_minute", "flights above " + metres(c.flight_height), Unit::PerMinute);
  if (played) flights.measured = s.flights_per_minute();
  flights.detail = "(" + std::to_string(s.flights) + ")";
  flights.target = Target::at_most(c.flights_max_per_minute);
  rows.push_back(flights.judged());

  FidelityRow high = row("high_or_out_per_hour", "above " + metres(c.high_height) + " or out of play", Unit::PerHour);
  if (played) high.measured = s.high_or_out_per_hour();
  high.detail = "(" + std::to_string(s.high_or_out) + ")";
  high.target = Target::at_most(c.high_or_out_max_per_hour);
  rows.push_back(high.judged());

  FidelityRow overruled = row("overruled_share", "perceived goals overruled", Unit::Fraction);
  overruled.measured = rate(s.play.goals_overruled, s.perceived_goals());
  overruled.detail = ratio(s.play.goals_overruled, s.perceived_goals());
  overruled.target = Target::at_most(c.max_overruled_share);
  rows.push_back(overruled.judged());

  FidelityRow max = row("max_height", "max height (ball centre)", Unit::Metres);
  if (played) max.measured = s.max_height;
  rows.push_back(max.judged());
  return rows;
}

std::vector<FidelityRow> table73_rows(const Table73Run& run, const FidelityConfig& c) {
  std::vector<FidelityRow> rows;
  const PlayStats& s = run.stats;
  std::string detail;
  if (s.goals_for == 0) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "(no goal in %.0f s)", s.sim_seconds);
    detail = buf;
  } else if (s.goals_for != 10) {
    detail = "(from " + std::to_string(s.goals_for) + (s.goals_for == 1 ? " goal)" : " goals)");
  }
  auto row = [&](const std::string& what, const std::string& name, Unit unit, double value, double thesis) {
    FidelityRow r;
    r.part = fidelity_part_name(FidelityPart::Table73);
    r.group = run.name;
    r.key = "table_7_3." + run.key + "." + what;
    r.name = name;
    r.unit = unit;
    if (s.goals_for > 0) r.measured = value;
    r.detail = detail;
    r.target = Target::within_factor(thesis, c.factor);
    r.thesis = thesis;
    return r.judged();
  };
  rows.push_back(row("seconds", "live seconds to score 10", Unit::Seconds, s.seconds_to_score_10(), run.thesis.seconds));
  rows.push_back(row("kicks", "kicks to score 10", Unit::Count, s.kicks_to_score_10(), run.thesis.kicks));
  return rows;
}

// ---- running ---------------------------------------------------------------------

int action_game_trials(const GameConfig& games, GameKind kind, int trials) {
  if (kind != GameKind::LockFast) return trials;
  return trials * static_cast<int>(games.speed_classes.size() + 1);
}

namespace {

// serializes progress calls from the pool's threads
class SharedProgress {
 public:
  SharedProgress(const FidelityProgress& p, FidelityPart part, double total) : p_(p), part_(part), total_(total) {
    if (p_) p_(part_, 0, total_);
  }
  void add(double d) {
    if (!p_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    done_ += d;
    p_(part_, done_, total_);
  }

 private:
  const FidelityProgress& p_;
  FidelityPart part_;
  double total_, done_ = 0;
  std::mutex mutex_;
};

std::vector<GameResult> play_action_games(const FidelityInputs& in, const FidelityOptions& o,
                                          const FidelityProgress& progress) {
  const int n = static_cast<int>(o.rods.size()) * kGameKinds;
  std::vector<GameResult> results(static_cast<std::size_t>(n));
  double total = 0;
  for (int j = 0; j < n; ++j) total += action_game_trials(in.games, static_cast<GameKind>(j % kGameKinds), o.trials);
  SharedProgress bar(progress, FidelityPart::ActionGames, total);
  ThreadPool pool(std::max(1, std::min(o.threads, n)));
  pool.run(n, [&](int j) {
    const RodRole rod = o.rods[static_cast<std::size_t>(j / kGameKinds)];
    const GameKind kind = static_cast<GameKind>(j % kGameKinds);
    GameTable table(GameTableConfig{in.env.sim, in.env.world, in.env.actions});
    GameOptions go;
    go.kind = kind;
    go.rod = rod;
    go.trials = action_game_trials(in.games, kind, o.trials);
    // the game's own seed: the same whichever rods are played
    go.seed = derive_seed(o.seed, static_cast<std::uint64_t>(rod) * kGameKinds + static_cast<std::uint64_t>(kind));
    go.speed_classes = true;
    int last = 0;
    results[static_cast<std::size_t>(j)] = play_game(table, in.games, go, [&](int done) {
      bar.add(done - last);
      last = done;
    });
  });
  return results;
}

BallHeightStats play_ball_height(const FidelityInputs& in, const FidelityOptions& o,
                                 const FidelityProgress& progress) {
  MdpEnvConfig env = in.env;
  env.opponent = in.targets.height_opponent;
  BallHeightOptions bo;
  bo.minutes = o.minutes;
  bo.seed = derive_seed(o.seed, 0, 2);
  bo.envs = in.targets.height_envs;
  bo.threads = o.threads;
  bo.low_height = in.targets.low_height;
  bo.flight_height = in.targets.flight_height;
  bo.high_height = in.targets.high_height;
  const double total = o.minutes * 60;
  if (progress) progress(FidelityPart::BallHeight, 0, total);
  return measure_ball_height(env, bo, [&](double seconds) {
    if (progress) progress(FidelityPart::BallHeight, std::min(seconds, total), total);
  });
}

std::vector<Table73Run> play_table73(const FidelityInputs& in, const FidelityOptions& o, int goals,
                                     const std::optional<TableData>& combined,
                                     const std::optional<TableData>& single, const FidelityProgress& progress) {
  const FidelityConfig& c = in.targets;
  MdpEnvConfig env = in.env;
  env.opponent = c.table73_opponent;
  env.serve.mode = c.table73_serve;
  std::vector<Table73Run> runs(4);
  runs[0] = {"decision_tree", "decision tree", "KiRo's decision tree (kick as soon as kick-able)", c.decision_tree, {}};
  runs[1] = {"clear_model", "Clear model", "the hand-set Clear model (dribble to the middle, kick forward)", c.clear_model, {}};
  runs[2] = {"combined_dribble", "Combined-Dribble", "", c.combined_dribble, {}};
  runs[3] = {"single_dribble", "Single-Dribble", "", c.single_dribble, {}};
  auto describe = [&](const std::optional<TableData>& data, const std::filesystem::path& file) {
    return (data ? file.string() + " (learning on while it plays)"
                 : std::string("an ADP table learning from scratch while it plays")) +
           (c.table73_small_game ? ", the small game's actions" : "");
  };
  runs[2].source = describe(combined, o.combined_table);
  runs[3].source = describe(single, o.single_table);

  SharedProgress bar(progress, FidelityPart::Table73, 4.0 * goals);
  ScoreOptions so;
  so.goals = goals;
  so.max_sim_seconds = c.max_sim_seconds;
  ThreadPool pool(std::max(1, std::min(o.threads, 4)));
  pool.run(4, [&](int k) {
    MdpEnvConfig e = env;
    if (k == 2) e.dribble = DribbleForm::Combined;
    if (k == 3) e.dribble = DribbleForm::Single;
    const std::optional<TableData>& data = k == 2 ? combined : single;
    if (k >= 2 && data) e.player = data->player;  // the transient rules saved with the table
    const MdpModel model(e.dribble);
    const std::uint64_t seed = derive_seed(o.seed, static_cast<std::uint64_t>(k), 3);
    std::unique_ptr<Selector> selector;
    if (k == 0) {
      selector = std::make_unique<DecisionTreeSelector>(model);
    } else if (k == 1) {
      selector = std::make_unique<ClearModelSelector>(model);
    } else {
      auto agent = data ? std::make_unique<AdpAgent>(data->make_agent(model, seed))
                        : std::make_unique<AdpAgent>(model, in.adp, rewards_of(e), seed);
      if (c.table73_small_game)
        agent->restrict_actions([&](MdpState st, MdpAction a) { return small_game_keeps(model, st, a); });
      agent->iterate_offline();
      agent->set_learning(true);
      agent->set_plan_before_choose(true);
      selector = std::move(agent);
    }
    MdpEnv env_k(e);
    ScoreOptions sk = so;
    sk.seed = seed;
    std::int64_t shown = 0;
    PlayStats s = play_until_goals(env_k, *selector, sk, [&](const PlayStats& st) {
      const std::int64_t now = std::min<std::int64_t>(st.goals_for, goals);
      bar.add(static_cast<double>(now - shown));
      shown = now;
    });
    bar.add(static_cast<double>(goals - shown));  // a run stopped by the time limit
    runs[static_cast<std::size_t>(k)].stats = s;
  });
  return runs;
}

}  // namespace

FidelityReport run_fidelity(const FidelityInputs& in, const FidelityOptions& o, const FidelityProgress& progress) {
  check_speed_classes(in.targets, in.games);
  FidelityReport rep;
  rep.options = o;
  if (rep.options.trials <= 0) rep.options.trials = in.targets.trials;
  rep.config = in.targets;
  rep.goals = o.goals > 0 ? o.goals : in.targets.goals;
  // the tables first: a bad file fails before anything is played
  std::optional<TableData> combined, single;
  if (!o.combined_table.empty()) combined = load_table(o.combined_table, DribbleForm::Combined);
  if (!o.single_table.empty()) single = load_table(o.single_table, DribbleForm::Single);

  rep.games = play_action_games(in, rep.options, progress);
  for (const GameResult& r : rep.games)
    for (FidelityRow& row : action_game_rows(r, in.targets)) rep.rows.push_back(std::move(row));

  rep.height = play_ball_height(in, o, progress);
  for (FidelityRow& row : ball_height_rows(rep.height, in.targets)) rep.rows.push_back(std::move(row));

  rep.table73 = play_table73(in, o, rep.goals, combined, single, progress);
  for (const Table73Run& run : rep.table73)
    for (FidelityRow& row : table73_rows(run, in.targets)) rep.rows.push_back(std::move(row));
  return rep;
}

}  // namespace kicker
