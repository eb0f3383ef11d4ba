#include "kicker/env/games/action_games.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <cstdio>
#include <cstdlib>

#include "kicker/env/actions/block_actions.h"
#include "kicker/env/actions/kick_actions.h"
#include "kicker/env/actions/lock_actions.h"
#include "kicker/env/actions/pass_actions.h"
#include "kicker/env/world/geometry.h"
#include "kicker/env/world/json_config.h"

namespace kicker {

namespace {

constexpr const char* kGameNames[kGameKinds] = {"lockfast",  "passparallel",    "passshortback",
                                                "passlongback", "touch", "kickimmediately",
                                                "kickslow", "kickfast"};

Region region_from_name(const JsonConfig::Node& n, const char* key) {
  std::string s = n.string(key);
  for (int i = 0; i < 5; ++i)
    if (s == region_name(static_cast<Region>(i))) return static_cast<Region>(i);
  n.fail(key, "'" + s + "' is not a region (Right1, Right0, Middle, Left0, Left1)");
}

// the y range the rod's figures cover, inside the walls
std::array<double, 2> reach_of(const TableConfig& t, RodRole rod, double margin) {
  return figures_y_reach(t, rod, margin);
}

// the y interval of a region for a rod, narrowed by margin and the reach
std::array<double, 2> region_span(const TableConfig& t, RodRole rod, Region region, double margin) {
  const double w = t.regions.width;
  int i = static_cast<int>(region);
  double lo = (i - 2.5) * w, hi = (i - 1.5) * w;
  std::array<double, 2> reach = reach_of(t, rod, margin);
  return {std::max(lo + margin, reach[0]), std::min(hi - margin, reach[1])};
}

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

double true_speed(const GameField& g) {
  const FieldBall b = g.ball();
  return std::hypot(b.velocity.x, b.velocity.y);
}

bool locked_on(const WorldModel& w, RodRole rod) {
  const Situation& s = w.situation();
  return s.locked && s.controller == Controller::Robot && s.rod == rod;
}

// the trial is over for the ball: a goal, out of play, or well past the rod
bool ball_gone(const GameField& g, RodRole rod) {
  if (g.goal() || g.ball_out_of_play()) return true;
  const FieldBall b = g.ball();
  double dx = b.position.x - rod_x(g.table(), Team::Robot, rod);
  return dx < -0.12 && b.velocity.x < 0;
}

// KICKER_GAME_TRACE set: the games print each cycle and trial (read once)
bool tracing() {
  static const bool on = std::getenv("KICKER_GAME_TRACE") != nullptr;
  return on;
}

// runs LockFast on a ball already passed; true once locked (seen locked for
// lock_cycles cycles, and truly still)
bool lock_fast(GameField& g, const GameConfig& c, RodRole rod, double* arrival_speed = nullptr) {
  LockFast lock(rod, g.actions());
  int run = 0;
  const double x_rod = rod_x(g.table(), Team::Robot, rod);
  const int cycles = static_cast<int>(std::lround(c.trial_seconds / g.period()));
  for (int k = 0; k < cycles; ++k) {
    const ActionStatus status = g.cycle(&lock);
    if (tracing()) {
      const FieldBall b = g.ball();
      std::fprintf(stderr, "lockfast k=%d %s ball=(%.3f,%.3f,%.3f) v=(%.2f,%.2f) angle=%.2f dx=%.3f locked=%d\n", k,
                   action_status_name(status), b.position.x, b.position.y, b.height, b.velocity.x, b.velocity.y,
                   g.world().rod(rod).angle, b.position.x - x_rod, locked_on(g.world(), rod) ? 1 : 0);
    }
    // the ball's speed as it arrives: when it is arrival_distance from the axis
    const FieldBall b = g.ball();
    if (arrival_speed && *arrival_speed < 0 && std::abs(b.position.x - x_rod) < c.arrival_distance)
      *arrival_speed = std::hypot(b.velocity.x, b.velocity.y);
    bool ok = locked_on(g.world(), rod) && true_speed(g) < g.table().speed_classes.still;
    run = ok ? run + 1 : 0;
    if (run >= c.lock_cycles) return true;
    if (ball_gone(g, rod)) return false;
  }
  return false;
}

// passes until the rod has locked the ball in [y0, y1] (start of the pass
// and kick games); false after start_attempts passes
bool start_locked(GameField& g, const GameConfig& c, RodRole rod, std::mt19937_64& rng,
                  std::array<double, 2> span) {
  for (int a = 0; a < c.start_attempts; ++a) {
    g.reset(rng(), rod);
    g.pass(uniform(rng, c.start_speeds[0], c.start_speeds[1]), uniform(rng, span[0], span[1]),
           c.pass_min_distance, c.release_offset);
    if (lock_fast(g, c, rod)) return true;
  }
  return false;
}

int cycles_of(const GameField& g, double seconds) {
  return static_cast<int>(std::lround(seconds / g.period()));
}

void add_outcome(GameResult& r, const std::string& name) {
  for (auto& [n, k] : r.outcomes)
    if (n == name) {
      ++k;
      return;
    }
  r.outcomes.emplace_back(name, 1);
}

CellCounts& cell_counts(GameResult& r, const RegionCell& cell) {
  for (CellCounts& c : r.cells)
    if (c.cell == cell) return c;
  r.cells.push_back({cell});
  return r.cells.back();
}

void play_lockfast(GameField& g, const GameConfig& c, GameResult& r, std::mt19937_64& rng) {
  const RodRole rod = r.options.rod;
  g.reset(rng(), rod);
  std::array<double, 2> reach = reach_of(g.table(), rod, c.y_margin);
  // Fig. 7.1 is a rate per speed class: the trials take the classes in turn
  // (each class equally often), the release speed uniform within the class
  // and lockfast_speeds; the ball is counted in the class it arrives in
  const SpeedClassCount& k = r.speed_classes[r.trials % r.speed_classes.size()];
  double v = uniform(rng, std::max(k.lo, c.lockfast_speeds[0]), std::min(k.hi, c.lockfast_speeds[1]));
  g.pass(v, uniform(rng, reach[0], reach[1]), c.pass_min_distance, c.release_offset);
  double arrival = -1;
  bool ok = lock_fast(g, c, rod, &arrival);
  if (arrival < 0) arrival = v;  // never arrived: counted at its release speed
  v = arrival;
  ++r.trials;
  r.successes += ok;
  add_outcome(r, ok ? "locked" : "not locked");
  for (SpeedClassCount& s : r.speed_classes)
    if (v >= s.lo && v < s.hi) {
      ++s.trials;
      s.successes += ok;
    }
}

void play_pass(GameField& g, const GameConfig& c, GameResult& r, std::mt19937_64& rng) {
  const RodRole rod = r.options.rod;
  const TableConfig& t = g.table();
  // the configured start, or the nearest region towards the middle that a
  // figure of the rod reaches (the goalkeeper's one figure stops 0.1 m
  // short of Left1)
  const Region wanted = c.start(r.options.kind, rod);
  Region start = wanted;
  auto reachable = [&](Region region) {
    const std::array<double, 2> span = region_span(t, rod, region, 0.0);
    return span[0] < span[1];
  };
  while (start != Region::Middle && !reachable(start))
    start = static_cast<Region>(static_cast<int>(start) + (start > Region::Middle ? -1 : 1));
  if (start != wanted) r.moved_start = GameResult::MovedStart{wanted, start};
  r.reach_y = reach_of(t, rod, 0.0)[1];
  if (!start_locked(g, c, rod, rng, region_span(t, rod, start, c.y_margin))) {
    ++r.not_started;
    return;
  }
  const WorldModel& w = g.world();
  RegionCell from{rod, w.region(rod), w.band(rod)};
  PassDirection dir = pass_direction(c, t, r.options.kind, rod, w.ball().y, w.rod(rod).slide);
  LockedPass::Kind kind = r.options.kind == GameKind::PassParallel    ? LockedPass::Kind::Parallel
                          : r.options.kind == GameKind::PassShortBack ? LockedPass::Kind::ShortBack
                                                                      : LockedPass::Kind::LongBack;
  LockedPass pass(rod, g.actions(), kind, dir);
  // count the cell of the observed ball every cycle
  std::map<int, int> stays;  // cell index in all_cells() → cycles
  std::vector<RegionCell> cells = all_cells();
  auto count = [&] {
    if (!w.ball_known()) return;
    std::optional<RegionCell> cell = cell_at(t, w.ball());
    if (!cell) return;
    for (std::size_t i = 0; i < cells.size(); ++i)
      if (cells[i] == *cell) ++stays[static_cast<int>(i)];
  };
  const int total = cycles_of(g, c.observe_seconds);
  bool done = false;
  std::optional<LockSlow> relock;
  if (c.after_pass == GameConfig::AfterPass::LockSlow) relock.emplace(rod, g.actions());
  for (int k = 0; k < total; ++k) {
    if (!done) {
      done = g.cycle(&pass) != ActionStatus::Running;
    } else if (relock) {
      // the ball is locked again (a failed LockSlow starts over by itself)
      g.cycle(&*relock);
    } else {
      // the figure turned parallel to the surface: the ball rolls undisturbed
      RodCommand& cmd = g.commands()[static_cast<int>(rod)];
      cmd = RodCommand{};
      cmd.slide = w.rod(rod).slide;
      cmd.angle = angle_nearest(w.rod(rod).angle, g.actions().angles.up);
      g.cycle(nullptr);
    }
    count();
    if (tracing()) {
      const FieldBall b = g.ball();
      std::fprintf(stderr, "k=%d done=%d ball=(%.3f,%.3f) v=(%.2f,%.2f) fig_y=%.3f angle=%.2f dx=%.3f cmd=%.3f slide=%.3f\n", k, done,
                   b.position.x, b.position.y, b.velocity.x, b.velocity.y,
                   w.figure_y(rod, w.figure(rod)), w.rod(rod).angle, w.dx(rod), g.commands()[static_cast<int>(rod)].slide, w.rod(rod).slide);
    }
    if (g.goal() || g.ball_out_of_play()) break;
  }
  ++r.trials;
  r.start_cell = from;
  const int d = dir == PassDirection::Left ? 1 : -1;
  bool ok = false;
  for (auto [i, n] : stays) {
    const RegionCell& cell = cells[static_cast<std::size_t>(i)];
    CellCounts& cc = cell_counts(r, cell);
    ++cc.reached;
    if (n <= c.stay_short) ++cc.stay_short;
    else if (n < c.stay_long) ++cc.stay_mid;
    else ++cc.stay_long;
    if (n < c.stay_long || cell.rod != rod) continue;
    switch (r.options.kind) {
      case GameKind::PassParallel:  // the next region in the pass direction
        ok |= static_cast<int>(cell.region) == static_cast<int>(from.region) + d;
        break;
      case GameKind::PassShortBack:  // the other lock band
        ok |= (from.band == Band::PositiveLock && cell.band == Band::NegativeLock) ||
              (from.band == Band::NegativeLock && cell.band == Band::PositiveLock);
        break;
      default:  // LongBack: from the wall to the centre
        ok |= cell.region == Region::Middle;
        break;
    }
  }
  r.successes += ok;
  add_outcome(r, ok ? "success" : "failure");
  if (tracing())
    std::fprintf(stderr, "trial %d: from %s, %s\n", r.trials, cell_name(from).c_str(), ok ? "success" : "failure");
}

void play_touch(GameField& g, const GameConfig& c, GameResult& r, std::mt19937_64& rng) {
  const RodRole rod = r.options.rod;
  const TableConfig& t = g.table();
  g.reset(rng(), rod);
  // the ball set still in the rod's control range (any band), figures
  // raised clear of it
  std::array<double, 2> reach = reach_of(t, rod, c.y_margin);
  const double range = t.bands.lock_outer - c.touch_band_margin;
  double x = rod_x(t, Team::Robot, rod) + uniform(rng, -range, range);
  g.place_rod(rod, g.actions().angles.raised);
  g.roll_ball({x, uniform(rng, reach[0], reach[1])}, {0, 0});
  const WorldModel& w = g.world();
  std::unique_ptr<AtomicAction> action;
  enum class Doing { Wait, Touch, LockSlow } doing = Doing::Wait;
  int lockslow_cycles = 0;
  bool locked = false;
  const int total = cycles_of(g, c.touch_seconds);
  for (int k = 0; k < total && !locked; ++k) {
    ActionStatus s = g.cycle(action.get());
    if (tracing()) {
      const FieldBall b = g.ball();
      std::fprintf(stderr, "k=%d %s %s ball=(%.3f,%.3f) v=(%.2f,%.2f) fig_y=%.3f angle=%.2f dx=%.3f band=%s\n", k,
                   action ? action->name() : "-", action_status_name(s), b.position.x, b.position.y,
                   b.velocity.x, b.velocity.y, w.figure_y(rod, w.figure(rod)), w.rod(rod).angle, w.dx(rod),
                   band_name(w.band(rod)));
    }
    const bool in_range = w.ball_known() && w.band(rod) != Band::None;
    const bool still = w.situation().speed == SpeedClass::Still;
    if (doing == Doing::Wait) {
      if (!in_range) break;
      if (still && k >= 3) {
        PassDirection dir = w.ball().y > 0 ? PassDirection::Right : PassDirection::Left;
        action = std::make_unique<Touch>(rod, g.actions(), dir);
        doing = Doing::Touch;
      }
    } else if (doing == Doing::Touch) {
      if (!in_range || s == ActionStatus::Failed) {
        ++r.touch_failure;
        break;
      }
      if (s == ActionStatus::Done) {
        ++r.touch_success;
        action = std::make_unique<LockSlow>(rod, g.actions());
        doing = Doing::LockSlow;
        lockslow_cycles = 0;
      }
    } else {
      if (s == ActionStatus::Done && true_speed(g) < t.speed_classes.still) {
        ++r.lockslow_success;
        locked = true;
        break;
      }
      if (!in_range || s == ActionStatus::Failed) {
        ++r.lockslow_failure;
        break;
      }
      // no lock in time (the ball stopped where no lock is possible, or the
      // press missed): LockSlow failed, touch again
      ++lockslow_cycles;
      if (lockslow_cycles >= cycles_of(g, c.lockslow_seconds)) {
        // pressed without a lock: a failure; never pressed (the ball came to
        // rest where no lock is possible): no chance for LockSlow, touch again
        if (static_cast<LockSlow*>(action.get())->pressed()) ++r.lockslow_failure;
        else ++r.lockslow_no_chance;
        action.reset();
        doing = Doing::Wait;
      }
    }
  }
  ++r.trials;
  r.successes += locked;
  add_outcome(r, locked ? "locked" : "lost or timed out");
}

void play_kick(GameField& g, const GameConfig& c, GameResult& r, std::mt19937_64& rng,
               double& speed_sum) {
  const RodRole rod = r.options.rod;
  const TableConfig& t = g.table();
  const WorldModel& w = g.world();
  std::unique_ptr<AtomicAction> kick;
  KickDirection want = KickDirection::Forward;
  if (r.options.kind == GameKind::KickImmediately) {
    g.reset(rng(), rod);
    std::array<double, 2> reach = reach_of(t, rod, c.y_margin);
    g.pass(uniform(rng, c.start_speeds[0], c.start_speeds[1]), uniform(rng, reach[0], reach[1]),
           c.pass_min_distance, c.release_offset);
    // SoftBlock until the ball is kick-able
    Block soft(rod, g.actions(), true);
    bool ready = false;
    for (int k = 0; k < cycles_of(g, c.trial_seconds) && !ready; ++k) {
      g.cycle(&soft);
      Band b = w.band(rod);
      ready = (b == Band::Kickable || b == Band::PositiveLock) &&
              w.situation().speed != SpeedClass::Fast && w.situation().speed != SpeedClass::Medium;
      if (ball_gone(g, rod)) break;
    }
    if (!ready) {
      ++r.not_started;
      return;
    }
    kick = std::make_unique<Kick>(rod, g.actions(), KickSpeed::Fast, KickDirection::Forward);
  } else {
    std::array<double, 2> reach = reach_of(t, rod, c.y_margin);
    if (!start_locked(g, c, rod, rng, reach)) {
      ++r.not_started;
      return;
    }
    // KickRight from the left half, KickLeft from the right half
    want = w.ball().y > 0 ? KickDirection::Right : KickDirection::Left;
    KickSpeed sp = r.options.kind == GameKind::KickFast ? KickSpeed::Fast : KickSpeed::Slow;
    kick = std::make_unique<Kick>(rod, g.actions(), sp, want);
  }
  ++r.trials;
  AimedKicks* aimed = nullptr;
  if (r.options.kind != GameKind::KickImmediately) {
    aimed = want == KickDirection::Left ? &r.kick_left : &r.kick_right;
    ++aimed->kicks;
  }
  const double x_rod = rod_x(t, Team::Robot, rod);
  std::string outcome = "missed";
  for (int k = 0; k < cycles_of(g, c.kick_seconds); ++k) {
    g.cycle(kick.get());
    const FieldBall b = g.ball();
    const double v = std::hypot(b.velocity.x, b.velocity.y);
    if (b.position.x - x_rod > t.bands.lock_outer + 0.02 && b.velocity.x > 0 && v >= c.kick_speed_min) {
      double deg = std::atan2(b.velocity.y, b.velocity.x) * 180.0 / M_PI;
      KickDirection got = deg > c.kick_forward_deg    ? KickDirection::Left
                          : deg < -c.kick_forward_deg ? KickDirection::Right
                                                      : KickDirection::Forward;
      outcome = got == KickDirection::Left ? "kicked left" : got == KickDirection::Right ? "kicked right" : "kicked forward";
      speed_sum += v;
      bool ok = r.options.kind == GameKind::KickImmediately ? true : got == want;
      r.successes += ok;
      if (aimed) {
        if (got == want) ++aimed->intended;
        else if (got == KickDirection::Forward) ++aimed->forward;
        else ++aimed->wrong_side;
      }
      break;
    }
    if (g.goal() || g.ball_out_of_play()) break;
  }
  if (aimed && outcome == "missed") ++aimed->missed;
  add_outcome(r, outcome);
}

}  // namespace

PassDirection pass_direction(const GameConfig& c, const TableConfig& t, GameKind kind, RodRole rod,
                             double ball_y, double slide) {
  // towards the middle of the table
  const PassDirection middle = ball_y > 0 ? PassDirection::Right : PassDirection::Left;
  if (kind != GameKind::PassShortBack) return middle;
  // PassShortBack: the other way when the figure has too little travel left
  // towards the middle for its foot to slip off the ball (the midfield's and
  // the attacker's figures locking in Left0) and more the other way
  const double travel = t.rod_type(rod).travel;
  const double ahead = middle == PassDirection::Right ? travel + slide : travel - slide;
  if (ahead < c.shortback_travel && 2 * travel - ahead > ahead)
    return middle == PassDirection::Right ? PassDirection::Left : PassDirection::Right;
  return middle;
}

const char* game_name(GameKind g) { return kGameNames[static_cast<int>(g)]; }

std::optional<GameKind> game_from_name(const std::string& name) {
  for (int i = 0; i < kGameKinds; ++i)
    if (name == kGameNames[i]) return static_cast<GameKind>(i);
  return std::nullopt;
}

GameConfig GameConfig::load(const std::filesystem::path& file) {
  JsonConfig doc = JsonConfig::load(file);
  JsonConfig::Node n = doc.root();
  GameConfig c;
  c.pass_min_distance = n.number("pass_min_distance", 0.0, 1.2);
  c.release_offset = n.number("release_offset", 0.0, 0.1);
  c.arrival_distance = n.number("arrival_distance", 0.0, 1.0);
  c.y_margin = n.number("y_margin", 0.0, 0.1);
  c.lockfast_speeds = n.numbers<2>("lockfast_speeds", 0.01, 10.0);
  if (c.lockfast_speeds[0] >= c.lockfast_speeds[1]) n.fail("lockfast_speeds", "needs lo < hi");
  c.speed_classes = {};
  {
    std::array<double, 3> b = n.numbers<3>("speed_classes", 0.01, 10.0);
    if (!(b[0] < b[1] && b[1] < b[2])) n.fail("speed_classes", "bounds must increase");
    c.speed_classes.assign(b.begin(), b.end());
    // every class gets its share of LockFast's trials: each must overlap the release speeds
    if (!(c.lockfast_speeds[0] < b[0] && b[2] < c.lockfast_speeds[1]))
      n.fail("speed_classes", "every class must overlap lockfast_speeds");
  }
  c.start_speeds = n.numbers<2>("start_speeds", 0.01, 10.0);
  if (c.start_speeds[0] >= c.start_speeds[1]) n.fail("start_speeds", "needs lo < hi");
  c.start_attempts = n.integer("start_attempts", 1, 100);
  c.trial_seconds = n.positive("trial_seconds");
  c.lock_cycles = n.integer("lock_cycles", 1, 1000);
  c.observe_seconds = n.positive("observe_seconds");
  if (n.has("after_pass")) {
    const std::string a = n.string("after_pass");
    if (a == "lockslow") c.after_pass = GameConfig::AfterPass::LockSlow;
    else if (a == "roll") c.after_pass = GameConfig::AfterPass::Roll;
    else n.fail("after_pass", "must be \"lockslow\" or \"roll\", not \"" + a + "\"");
  }
  c.stay_short = n.integer("stay_short", 1, 1000);
  c.stay_long = n.integer("stay_long", c.stay_short + 1, 1000);
  c.touch_seconds = n.positive("touch_seconds");
  c.touch_band_margin = n.number("touch_band_margin", 0.0, 0.04);
  c.lockslow_seconds = n.positive("lockslow_seconds");
  c.kick_seconds = n.positive("kick_seconds");
  c.kick_speed_min = n.positive("kick_speed_min");
  c.kick_forward_deg = n.number("kick_forward_deg", 0.0, 90.0);
  c.shortback_travel = n.number("shortback_travel", 0.0, 0.5);
  if (n.has("runner")) {
    JsonConfig::Node run = n.at("runner");
    c.settle_seconds = run.number("settle_seconds", 0.0, 10.0);
    c.operator_seconds = run.positive("operator_seconds");
  }
  JsonConfig::Node s = n.at("starts");
  c.parallel_start = region_from_name(s, "passparallel");
  c.shortback_start = region_from_name(s, "passshortback");
  c.longback_start = region_from_name(s, "passlongback");
  if (s.has("rods")) {
    JsonConfig::Node rods = s.at("rods");
    for (int i = 0; i < kRodsPerTeam; ++i) {
      const char* name = rod_role_name(static_cast<RodRole>(i));
      if (!rods.has(name)) continue;
      JsonConfig::Node r = rods.at(name);
      RodStarts& rs = c.rod_starts[static_cast<std::size_t>(i)];
      if (r.has("passparallel")) rs.parallel = region_from_name(r, "passparallel");
      if (r.has("passshortback")) rs.shortback = region_from_name(r, "passshortback");
      if (r.has("passlongback")) rs.longback = region_from_name(r, "passlongback");
    }
  }
  doc.finish();
  return c;
}

Region GameConfig::start(GameKind kind, RodRole rod) const {
  const RodStarts& r = rod_starts[static_cast<std::size_t>(rod)];
  switch (kind) {
    case GameKind::PassParallel: return r.parallel.value_or(parallel_start);
    case GameKind::PassShortBack: return r.shortback.value_or(shortback_start);
    default: return r.longback.value_or(longback_start);
  }
}

GameResult play_game(GameField& table, const GameConfig& config, const GameOptions& options,
                     const std::function<void(int)>& progress) {
  return play_game(table, config, options, [&progress](int done, const GameResult&) {
    if (progress) progress(done);
  });
}

GameResult play_game(GameField& table, const GameConfig& config, const GameOptions& options,
                     const std::function<void(int, const GameResult&)>& watch) {
  GameResult r;
  r.options = options;
  if (options.kind == GameKind::LockFast) {
    double lo = 0;
    for (std::size_t i = 0; i <= config.speed_classes.size(); ++i) {
      double hi = i < config.speed_classes.size() ? config.speed_classes[i] : 1e9;
      char label[64];
      if (i == 0) std::snprintf(label, sizeof label, "< %.1f m/s", hi);
      else if (i == config.speed_classes.size()) std::snprintf(label, sizeof label, "> %.1f m/s", lo);
      else std::snprintf(label, sizeof label, "%.1f-%.1f m/s", lo, hi);
      r.speed_classes.push_back({label, lo, hi});
      lo = hi;
    }
  }
  std::mt19937_64 rng(options.seed);
  double speed_sum = 0;
  const double t0 = 0;
  double sim_seconds = t0;
  for (int i = 0; i < options.trials && !table.stopped(); ++i) {
    switch (options.kind) {
      case GameKind::LockFast: play_lockfast(table, config, r, rng); break;
      case GameKind::PassParallel:
      case GameKind::PassShortBack:
      case GameKind::PassLongBack: play_pass(table, config, r, rng); break;
      case GameKind::Touch: play_touch(table, config, r, rng); break;
      default: play_kick(table, config, r, rng, speed_sum); break;
    }
    sim_seconds += table.trial_time();
    if (watch) watch(i + 1, r);
  }
  r.sim_seconds = sim_seconds;
  if (options.kind == GameKind::KickImmediately || options.kind == GameKind::KickSlow ||
      options.kind == GameKind::KickFast) {
    int kicked = 0;
    for (auto& [n, k] : r.outcomes)
      if (n.rfind("kicked", 0) == 0) kicked += k;
    r.mean_kick_speed = kicked > 0 ? speed_sum / kicked : 0.0;
  }
  std::sort(r.cells.begin(), r.cells.end(), [](const CellCounts& a, const CellCounts& b) {
    return cell_name(a.cell) < cell_name(b.cell);
  });
  return r;
}

nlohmann::json AimedKicks::to_json() const {
  return {{"kicks", kicks}, {"intended", intended}, {"forward", forward}, {"wrong_side", wrong_side},
          {"missed", missed}};
}

nlohmann::json GameResult::to_json() const {
  nlohmann::json j;
  j["game"] = game_name(options.kind);
  j["rod"] = rod_role_name(options.rod);
  j["seed"] = options.seed;
  j["trials"] = trials;
  j["successes"] = successes;
  j["rate"] = rate();
  j["not_started"] = not_started;
  j["sim_seconds"] = sim_seconds;
  for (auto& [n, k] : outcomes) j["outcomes"][n] = k;
  if (options.kind == GameKind::LockFast) {
    for (const SpeedClassCount& s : speed_classes)
      j["speed_classes"].push_back({{"class", s.label}, {"trials", s.trials}, {"successes", s.successes},
                                    {"rate", s.trials ? double(s.successes) / s.trials : 0.0}});
  }
  if (options.kind == GameKind::Touch) {
    j["touch"] = {{"success", touch_success}, {"failure", touch_failure}};
    j["lockslow"] = {{"success", lockslow_success}, {"failure", lockslow_failure},
                     {"no_chance", lockslow_no_chance}};
  }
  if (!cells.empty()) {
    if (start_cell) j["start_cell"] = cell_name(*start_cell);
    if (moved_start)
      j["moved_start"] = {{"wanted", region_name(moved_start->wanted)}, {"played", region_name(moved_start->played)}};
    for (const CellCounts& c : cells)
      j["cells"].push_back({{"cell", cell_name(c.cell)}, {"reached", c.reached},
                            {"stay_short", c.stay_short}, {"stay_mid", c.stay_mid},
                            {"stay_long", c.stay_long}});
  }
  if (options.kind == GameKind::KickSlow || options.kind == GameKind::KickFast)
    j["aimed"] = {{"left", kick_left.to_json()}, {"right", kick_right.to_json()}};
  if (mean_kick_speed > 0) j["mean_kick_speed"] = mean_kick_speed;
  return j;
}

void plot_game(const GameResult& r, const TableConfig& table, const std::filesystem::path& png) {
  char buf[64];
  auto frac = [](int a, int n) { return n > 0 ? static_cast<double>(a) / n : 0.0; };
  const std::string rod = rod_role_name(r.options.rod);
  switch (r.options.kind) {
    case GameKind::LockFast: {
      BarChart chart;
      chart.title = "LockFast success by ball speed (" + rod + ", " + std::to_string(r.trials) + " trials)";
      chart.x_label = "ball speed";
      chart.y_label = "success rate";
      for (const SpeedClassCount& s : r.speed_classes) {
        std::snprintf(buf, sizeof buf, "%d/%d", s.successes, s.trials);
        BarChart::Bar bar{s.label, frac(s.successes, s.trials), buf, std::nullopt};
        // Fig. 7.1: every lock below 0.5 m/s, rarely one above 1.3 m/s
        if (s.hi <= 0.5 + 1e-9) bar.reference = 1.0;
        if (s.lo >= 1.3 - 1e-9) bar.reference = 0.1;
        chart.bars.push_back(bar);
      }
      chart.reference_legend = "thesis (Fig. 7.1, read from the text)";
      draw_bar_chart(chart, png);
      return;
    }
    case GameKind::Touch: {
      BarChart chart;
      chart.title = "Touch and LockSlow (" + rod + ", " + std::to_string(r.trials) + " games)";
      chart.y_label = "success rate";
      int tn = r.touch_success + r.touch_failure, ln = r.lockslow_success + r.lockslow_failure;
      std::snprintf(buf, sizeof buf, "%d/%d", r.touch_success, tn);
      chart.bars.push_back({"Touch", frac(r.touch_success, tn), buf, 76.0 / 79.0});
      std::snprintf(buf, sizeof buf, "%d/%d", r.lockslow_success, ln);
      chart.bars.push_back({"LockSlow", frac(r.lockslow_success, ln), buf, 29.0 / 40.0});
      chart.reference_legend = "thesis (Table 7.1)";
      draw_bar_chart(chart, png);
      return;
    }
    case GameKind::PassParallel:
    case GameKind::PassShortBack:
    case GameKind::PassLongBack: {
      const char* titles[4] = {"(a) reached regions", "(b) stays 1-4 cycles", "(c) stays 5-9 cycles",
                               "(d) stays >= 10 cycles"};
      std::vector<RegionMap> panels(4);
      for (int p = 0; p < 4; ++p) {
        panels[p].title = titles[p];
        panels[p].highlight = r.start_cell;
        for (const CellCounts& c : r.cells) {
          int v = p == 0 ? c.reached : p == 1 ? c.stay_short : p == 2 ? c.stay_mid : c.stay_long;
          if (v == 0) continue;
          std::snprintf(buf, sizeof buf, "%d/%d", v, r.trials);
          panels[p].cells.push_back({c.cell, frac(v, r.trials), buf});
        }
      }
      std::string name = r.options.kind == GameKind::PassParallel    ? "PassParallel"
                         : r.options.kind == GameKind::PassShortBack ? "PassShortBack"
                                                                     : "PassLongBack";
      std::snprintf(buf, sizeof buf, " (%s, %d passes, success %.0f%%)", rod.c_str(), r.trials, 100 * r.rate());
      draw_region_maps(table, panels, name + buf, png);
      return;
    }
    default: {
      BarChart chart;
      chart.title = std::string(game_name(r.options.kind)) + " outcomes (" + rod + ", " +
                    std::to_string(r.trials) + " kicks)";
      chart.y_label = "fraction of kicks";
      for (const char* o : {"kicked left", "kicked forward", "kicked right", "missed"}) {
        int n = 0;
        for (auto& [name, k] : r.outcomes)
          if (name == o) n = k;
        std::snprintf(buf, sizeof buf, "%d/%d", n, r.trials);
        chart.bars.push_back({o, frac(n, r.trials), buf, std::nullopt});
      }
      draw_bar_chart(chart, png);
      return;
    }
  }
}

}  // namespace kicker
