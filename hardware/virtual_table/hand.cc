#include "kicker/hardware/virtual_table/hand.h"

#include <cmath>
#include <numbers>
#include <string>

#include "kicker/env/world/geometry.h"
#include "kicker/env/world/json_config.h"

namespace kicker {

HandConfig HandConfig::load(const std::filesystem::path& file) {
  JsonConfig doc = JsonConfig::load(file);
  JsonConfig::Node n = doc.root();
  HandConfig c;
  c.up_tolerance = n.number("up_tolerance", 0, 1.5);
  c.settle = n.number("settle", 0, 60);
  c.interval = n.positive("interval");
  c.min_interval = n.number("min_interval", 0, 600);
  c.still_speed = n.number("still_speed", 0, 1);
  c.edge_gap = n.number("edge_gap", 0, 0.2);
  c.x_range = n.numbers<2>("x_range", -0.6, 0.6);
  if (c.x_range[0] > c.x_range[1]) n.fail("x_range", "the lower end is above the upper");
  c.angle_spread = n.number("angle_spread", 0, 1.4);
  c.speed_range = n.numbers<2>("speed_range", 0.01, 10);
  if (c.speed_range[0] > c.speed_range[1]) n.fail("speed_range", "the lower end is above the upper");
  JsonConfig::Node p = n.at("place");
  const std::string rod = p.string("rod");
  bool known = false;
  for (int i = 0; i < kRodsPerTeam; ++i)
    if (rod == rod_role_name(static_cast<RodRole>(i))) {
      c.place.rod = static_cast<RodRole>(i);
      known = true;
    }
  if (!known) p.fail("rod", "'" + rod + "' is no rod (goalkeeper, defender, midfield, attacker)");
  c.place.wound_angle = p.number("wound_angle", -std::numbers::pi, std::numbers::pi);
  c.place.tolerance = p.number("tolerance", 0, 1.5);
  c.place.wait = p.number("wait", 0, 60);
  c.place.interval = p.number("interval", 0, 600);
  c.place.dx = p.number("dx", -0.1, 0.1);
  c.place.y_margin = p.number("y_margin", 0, 0.2);
  doc.finish();
  return c;
}

void LiftedOpponent::act(const Observation&, RodCommands& commands) {
  for (RodCommand& c : commands) c = RodCommand{0, 0.5 * std::numbers::pi};
}

Hand::Hand(const HandConfig& config, std::uint64_t seed) : config_(config), rng_(seed) {}

void Hand::after_period(SimTable& sim) {
  const double t = sim.time();
  const RodStates rods = sim.rods(Team::Robot);
  const BallState b = sim.ball();
  const TableConfig& table = sim.table();
  // a ball the referee keeps out of view (after a goal) is not at hand
  const bool on_table = b.position.z < table.field.wall_height && std::abs(b.position.x) < 0.5 * table.field.length;
  const double horizontal = std::sin(config_.up_tolerance);
  // every robot figure horizontal: a roll across the field
  bool up = true, others_up = true;
  for (int i = 0; i < kRodsPerTeam; ++i) {
    const bool h = std::abs(std::cos(rods[static_cast<std::size_t>(i)].angle)) < horizontal;
    up = up && h;
    if (i != static_cast<int>(config_.place.rod)) others_up = others_up && h;
  }
  up_since_ = up ? (up_since_ < 0 ? t : up_since_) : -1;
  const bool still = std::hypot(b.velocity.x, b.velocity.y) < config_.still_speed;
  const double since = t - last_roll_;
  if (up && on_table && t - up_since_ >= config_.settle &&
      (since >= config_.interval || (still && since >= config_.min_interval)))
    roll(sim);
  // the kicking rod waiting wound up, the others up: a ball laid before it
  const double a = rods[static_cast<std::size_t>(config_.place.rod)].angle;
  const bool wound =
      others_up && std::abs(std::remainder(a - config_.place.wound_angle, 2 * std::numbers::pi)) < config_.place.tolerance;
  wound_since_ = wound ? (wound_since_ < 0 ? t : wound_since_) : -1;
  if (wound && t - wound_since_ >= config_.place.wait && t - last_lay_ >= config_.place.interval) lay(sim);
}

void Hand::roll(SimTable& sim) {
  const TableConfig& table = sim.table();
  // from the side wall of a random side, across the field, rolling
  std::uniform_real_distribution<double> x(config_.x_range[0], config_.x_range[1]),
      heading(-config_.angle_spread, config_.angle_spread), speed(config_.speed_range[0], config_.speed_range[1]);
  const double side = std::bernoulli_distribution(0.5)(rng_) ? 1.0 : -1.0;
  const double r = table.ball.radius;
  const double y = side * (0.5 * table.field.width - table.field.side_strip_width - config_.edge_gap);
  const double x0 = x(rng_), a = heading(rng_), v = speed(rng_);
  const Vec3 vel{v * std::sin(a), -side * v * std::cos(a), 0};
  // rolling without slipping on the field (z up): v = ω × r ẑ
  sim.place_ball({x0, y, r}, vel, {-vel.y / r, vel.x / r, 0});
  last_roll_ = sim.time();
  ++rolls_;
}

void Hand::lay(SimTable& sim) {
  const TableConfig& table = sim.table();
  const std::array<double, 2> reach = figures_y_reach(table, config_.place.rod, config_.place.y_margin);
  const double y = std::uniform_real_distribution<double>(reach[0], reach[1])(rng_);
  sim.place_ball({rod_x(table, Team::Robot, config_.place.rod) + config_.place.dx, y, table.ball.radius});
  last_lay_ = sim.time();
  ++laid_;
}

}  // namespace kicker
