#include "kicker/env/gym/rod_env.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>

#include "kicker/env/sim/renderer.h"
#include "kicker/env/world/json_config.h"

namespace kicker {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();
[[maybe_unused]] constexpr int kRobotObs = 5 + 4 * kRodsPerTeam;
[[maybe_unused]] constexpr int kPrivilegedObs = 6 + 4 * kRodsPerTeam;

double wrap(double a) { return a - 2 * kPi * std::floor((a + kPi) / (2 * kPi)); }

void append_rods(std::vector<double>& o, const TableConfig& t, const RodStates& rods) {
  for (int i = 0; i < kRodsPerTeam; ++i) {
    double travel = t.rods[i].travel;
    o.push_back(travel > 0 ? rods[i].slide / travel : 0.0);
    o.push_back(wrap(rods[i].angle));
    o.push_back(rods[i].slide_velocity);
    o.push_back(rods[i].angle_velocity);
  }
}

}  // namespace

const char* truncation_name(Truncation t) {
  switch (t) {
    case Truncation::None: return "none";
    case Truncation::TimeLimit: return "time_limit";
    case Truncation::Stalled: return "stalled";
    case Truncation::OutOfPlay: return "out_of_play";
  }
  return "?";
}

RodEnvConfig RodEnvConfig::load(const std::filesystem::path& file) {
  JsonConfig doc = JsonConfig::load(file);
  JsonConfig::Node root = doc.root();
  RodEnvConfig c;
  c.sim = SimConfig::load(root.file_path("sim"));
  c.episode_seconds = root.number("episode_seconds", 0.02, 1e6);
  c.stall_seconds = root.number("stall_seconds", 0.02, 1e6);
  c.privileged = root.boolean("privileged");
  JsonConfig::Node s = root.at("serve");
  const TableConfig& t = c.sim.table;
  auto x = s.numbers<2>("x_range", -t.field.length / 2, t.field.length / 2);
  auto y = s.numbers<2>("y_range", -t.field.width / 2 + t.ball.radius, t.field.width / 2 - t.ball.radius);
  auto v = s.numbers<2>("speed_range", 0.0, 20.0);
  if (x[0] > x[1]) s.fail("x_range", "low exceeds high");
  if (y[0] > y[1]) s.fail("y_range", "low exceeds high");
  if (v[0] > v[1]) s.fail("speed_range", "low exceeds high");
  c.serve = {x[0], x[1], y[0], y[1], v[0], v[1]};
  JsonConfig::Node r = root.at("render");
  c.render.camera = r.string("camera");
  if (c.render.camera != "top" && c.render.camera != "below") r.fail("camera", "must be \"top\" or \"below\"");
  c.render.width = r.integer("width", 16, t.cameras.offscreen_width);
  c.render.height = r.integer("height", 16, t.cameras.offscreen_height);
  doc.finish();
  return c;
}

struct RodEnv::Impl {
  RodEnvConfig config;
  SimTable sim;
  Box obs_space, act_space;
  std::mt19937_64 rng;
  bool seeded = false;
  double reach = 0;
  double stalled_since = -1;         // sim time the ball became stalled, −1 if not
  std::optional<Vec2> last_ball, prev_ball;  // last two camera positions
  double last_ball_time = 0, prev_ball_time = 0;
  std::unique_ptr<Renderer> renderer;

  explicit Impl(const RodEnvConfig& c) : config(c), sim(c.sim) {
    const TableConfig& t = config.sim.table;
    reach = rod_reach(t);
    // spaces
    act_space.shape = {4 * kRodsPerTeam};
    for (int i = 0; i < kRodsPerTeam; ++i) {
      act_space.low.insert(act_space.low.end(), {-1.0, -kPi, 0.0, 0.0});
      act_space.high.insert(act_space.high.end(), {1.0, kPi, 1.0, 1.0});
    }
    double bx = t.field.length / 2 + t.field.goal_depth, by = t.field.width / 2;
    auto rods_bounds = [&](Box& b) {
      for (int i = 0; i < kRodsPerTeam; ++i) {
        b.low.insert(b.low.end(), {-1.0, -kPi, -kInf, -kInf});
        b.high.insert(b.high.end(), {1.0, kPi, kInf, kInf});
      }
    };
    obs_space.low = {0.0, -bx, -by, -kInf, -kInf};
    obs_space.high = {1.0, bx, by, kInf, kInf};
    rods_bounds(obs_space);
    if (config.privileged) {
      obs_space.low.insert(obs_space.low.end(), {-kInf, -kInf, -kInf, -kInf, -kInf, -kInf});
      obs_space.high.insert(obs_space.high.end(), {kInf, kInf, kInf, kInf, kInf, kInf});
      rods_bounds(obs_space);
    }
    obs_space.shape = {static_cast<int>(obs_space.low.size())};
  }

  // track the last two camera positions for the velocity estimate
  void note_camera(const Observation& o) {
    if (!o.ball) return;
    if (last_ball && o.ball_time == last_ball_time) return;
    prev_ball = last_ball;
    prev_ball_time = last_ball_time;
    last_ball = o.ball;
    last_ball_time = o.ball_time;
  }

  std::vector<double> observe(const Observation& o) {
    note_camera(o);
    std::vector<double> v;
    v.reserve(obs_space.low.size());
    v.push_back(o.ball ? 1.0 : 0.0);
    Vec2 p = last_ball.value_or(Vec2{});
    v.push_back(p.x);
    v.push_back(p.y);
    double vx = 0, vy = 0;
    if (last_ball && prev_ball && last_ball_time > prev_ball_time) {
      double dt = last_ball_time - prev_ball_time;
      vx = (last_ball->x - prev_ball->x) / dt;
      vy = (last_ball->y - prev_ball->y) / dt;
    }
    v.push_back(vx);
    v.push_back(vy);
    append_rods(v, config.sim.table, o.rods);
    if (config.privileged) {
      BallState b = sim.ball();
      v.insert(v.end(), {b.position.x, b.position.y, b.position.z, b.velocity.x, b.velocity.y, b.velocity.z});
      append_rods(v, config.sim.table, sim.rods(Team::Opponent));
    }
    return v;
  }

  StepInfo info(const Observation& o) const {
    StepInfo i;
    i.sim_time = sim.time();
    i.goal = sim.goal();
    i.true_ball = sim.ball();
    i.ball_seen = o.ball.has_value();
    i.cycle = sim.cycle();
    return i;
  }

  // a still ball that no rod of either team can reach
  bool ball_stalled() const {
    const TableConfig& t = config.sim.table;
    BallState b = sim.ball();
    if (std::hypot(b.velocity.x, b.velocity.y) >= t.speed_classes.still) return false;
    for (Team team : {Team::Robot, Team::Opponent})
      for (int i = 0; i < kRodsPerTeam; ++i)
        if (std::abs(b.position.x - rod_x(t, team, static_cast<RodRole>(i))) <= reach) return false;
    return true;
  }
};

RodEnv::RodEnv(const RodEnvConfig& config) : impl_(std::make_unique<Impl>(config)) {}
RodEnv::~RodEnv() = default;
RodEnv::RodEnv(RodEnv&&) noexcept = default;
RodEnv& RodEnv::operator=(RodEnv&&) noexcept = default;

ResetResult RodEnv::reset(std::optional<std::uint64_t> seed, const ResetOptions& options) {
  Impl& e = *impl_;
  if (seed) {
    e.rng.seed(*seed);
    e.seeded = true;
  } else if (!e.seeded) {
    e.rng.seed(std::random_device{}());
    e.seeded = true;
  }
  // the table's own randomness (sensor noise, opponent) follows from ours
  e.sim.reset(e.rng());
  const RodEnvConfig::Serve& s = e.config.serve;
  std::uniform_real_distribution<double> ux(s.x_lo, s.x_hi), uy(s.y_lo, s.y_hi), uv(s.speed_lo, s.speed_hi),
      ua(-kPi, kPi);
  double r = e.config.sim.table.ball.radius;
  Vec3 p{ux(e.rng), uy(e.rng), r};
  double speed = uv(e.rng), dir = ua(e.rng);
  Vec3 v{speed * std::cos(dir), speed * std::sin(dir), 0};
  if (options.ball_position) p = *options.ball_position;
  if (options.ball_velocity) v = *options.ball_velocity;
  // a rolling ball: spin matching its velocity
  e.sim.place_ball(p, v, {-v.y / r, v.x / r, 0});
  e.stalled_since = -1;
  e.last_ball.reset();
  e.prev_ball.reset();
  Observation o = e.sim.read();
  return {e.observe(o), e.info(o)};
}

StepResult RodEnv::step(const std::vector<double>& action) {
  Impl& e = *impl_;
  const TableConfig& t = e.config.sim.table;
  if (action.size() != e.act_space.low.size())
    throw std::invalid_argument("RodEnv::step: action has " + std::to_string(action.size()) + " values, expected " +
                                std::to_string(e.act_space.low.size()));
  RodStates now = e.sim.rods(Team::Robot);
  RodCommands cmd{};
  for (int i = 0; i < kRodsPerTeam; ++i) {
    double a[4];
    for (int k = 0; k < 4; ++k) {
      double x = action[4 * i + k];
      if (std::isnan(x)) throw std::invalid_argument("RodEnv::step: action[" + std::to_string(4 * i + k) + "] is NaN");
      a[k] = std::clamp(x, e.act_space.low[4 * i + k], e.act_space.high[4 * i + k]);
    }
    const RodTypeConfig& rt = t.rods[i];
    RodCommand& c = cmd[i];
    c.slide = a[0] * rt.travel;
    // the equivalent of the target angle nearest the current angle
    c.angle = now[i].angle + wrap(a[1] - now[i].angle);
    c.slide_speed = a[2] * rt.slide_speed;
    c.angle_speed = a[2] * t.rotary.speed;
    c.force_limit = a[3] * rt.slide_force_max;
    c.torque_limit = a[3] * rt.torque_max;
  }
  return step(cmd);
}

StepResult RodEnv::step(const RodCommands& cmd) {
  Impl& e = *impl_;
  e.sim.write(cmd);
  Observation o = e.sim.read();

  StepResult r;
  r.observation = e.observe(o);
  r.info = e.info(o);
  if (r.info.goal == GoalEvent::RobotScored) r.reward = 1;
  if (r.info.goal == GoalEvent::OpponentScored) r.reward = -1;
  r.terminated = r.info.goal != GoalEvent::None;
  if (!r.terminated) {
    if (e.sim.ball_out_of_play()) {
      r.info.truncation = Truncation::OutOfPlay;
    } else if (e.ball_stalled()) {
      if (e.stalled_since < 0) e.stalled_since = e.sim.time();
      if (e.sim.time() - e.stalled_since >= e.config.stall_seconds - 1e-9) r.info.truncation = Truncation::Stalled;
    } else {
      e.stalled_since = -1;
    }
    if (r.info.truncation == Truncation::None && e.sim.time() >= e.config.episode_seconds - 1e-9)
      r.info.truncation = Truncation::TimeLimit;
  }
  r.truncated = r.info.truncation != Truncation::None;
  return r;
}

const Box& RodEnv::observation_space() const { return impl_->obs_space; }
const Box& RodEnv::action_space() const { return impl_->act_space; }
const RodEnvConfig& RodEnv::config() const { return impl_->config; }
SimTable& RodEnv::sim() { return impl_->sim; }
void RodEnv::set_opponent(std::shared_ptr<OpponentPolicy> policy) { impl_->sim.set_opponent(std::move(policy)); }

Image RodEnv::render() {
  Impl& e = *impl_;
  if (!e.renderer)
    e.renderer = std::make_unique<Renderer>(e.sim.model(), e.config.render.width, e.config.render.height);
  return e.renderer->render(e.sim.data(), e.config.render.camera);
}

}  // namespace kicker
