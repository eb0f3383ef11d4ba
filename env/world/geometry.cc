#include "kicker/env/world/geometry.h"

#include <algorithm>
#include <cmath>

namespace kicker {

double rod_x(const TableConfig& t, Team team, RodRole role) {
  double x = t.rod_type(role).x;
  return team == Team::Robot ? x : -x;
}

double figure_y(const TableConfig& t, RodRole role, int figure, double slide) {
  const RodTypeConfig& r = t.rod_type(role);
  return (figure - 0.5 * (r.figures - 1)) * r.spacing + slide;
}

double slide_for(const TableConfig& t, RodRole role, int figure, double y) {
  const RodTypeConfig& r = t.rod_type(role);
  return std::clamp(y - figure_y(t, role, figure, 0.0), -r.travel, r.travel);
}

int figure_for(const TableConfig& t, RodRole role, double y, int preferred) {
  const RodTypeConfig& r = t.rod_type(role);
  // distance from y to the interval a figure can reach
  auto gap = [&](int i) {
    double c = figure_y(t, role, i, 0.0);
    return std::max(0.0, std::abs(y - c) - r.travel);
  };
  if (preferred >= 0 && preferred < r.figures && gap(preferred) == 0.0) return preferred;
  int best = 0;
  double best_d = std::abs(y - figure_y(t, role, 0, 0.0)) + gap(0) * 1e3;
  for (int i = 1; i < r.figures; ++i) {
    double d = std::abs(y - figure_y(t, role, i, 0.0)) + gap(i) * 1e3;
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  return best;
}

std::array<double, 2> figures_y_reach(const TableConfig& t, RodRole role, double margin) {
  const RodTypeConfig& r = t.rod_type(role);
  double lo = figure_y(t, role, 0, -r.travel);
  double hi = figure_y(t, role, r.figures - 1, r.travel);
  double wall = 0.5 * t.field.width - t.ball.radius;
  return {std::max(lo, -wall) + margin, std::min(hi, wall) - margin};
}

double rod_reach(const TableConfig& t) {
  // the foot (a capsule of foot_radius() around foot_centre()) touches a
  // ball on the field up to where the two are a radius plus a foot radius apart
  const double drop = t.rod.axis_height - t.ball.radius;  // axis above the ball centre
  const double l = t.foot_centre() + t.foot_radius() + t.ball.radius;
  return l > drop ? std::sqrt(l * l - drop * drop) : 0.0;
}

const char* band_name(Band b) {
  switch (b) {
    case Band::None: return "None";
    case Band::NegativeLock: return "NegativeLock";
    case Band::Kickable: return "Kickable";
    case Band::PositiveLock: return "PositiveLock";
  }
  return "?";
}

Band band_of(const TableConfig& t, double dx) {
  double a = std::abs(dx);
  if (a <= t.bands.kickable) return Band::Kickable;
  if (a <= t.bands.lock_outer) return dx > 0 ? Band::PositiveLock : Band::NegativeLock;
  return Band::None;
}

const char* region_name(Region r) {
  switch (r) {
    case Region::Right1: return "Right1";
    case Region::Right0: return "Right0";
    case Region::Middle: return "Middle";
    case Region::Left0: return "Left0";
    case Region::Left1: return "Left1";
  }
  return "?";
}

std::optional<Region> region_of(const TableConfig& t, RodRole role, double y) {
  double half_field = 0.5 * t.field.width;
  if (std::abs(y) > half_field) return std::nullopt;
  // index 0..4 from Right1 to Left1; regions centred on y = 0
  int i = static_cast<int>(std::floor(y / t.regions.width + 2.5));
  i = std::clamp(i, 0, 4);
  if (role == RodRole::Goalkeeper) i = std::clamp(i, 1, 3);
  return static_cast<Region>(i);
}

const char* speed_class_name(SpeedClass c) {
  switch (c) {
    case SpeedClass::Still: return "Still";
    case SpeedClass::Slow: return "Slow";
    case SpeedClass::Medium: return "Medium";
    case SpeedClass::Fast: return "Fast";
  }
  return "?";
}

SpeedClass speed_class(const TableConfig& t, double speed) {
  if (speed < t.speed_classes.still) return SpeedClass::Still;
  if (speed < t.speed_classes.slow) return SpeedClass::Slow;
  if (speed < t.speed_classes.medium) return SpeedClass::Medium;
  return SpeedClass::Fast;
}

}  // namespace kicker
