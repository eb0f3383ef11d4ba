#include "kicker/env/opponents/tracker.h"

#include <cmath>

#include "kicker/env/world/geometry.h"

namespace kicker {

Tracker::Tracker(const TableConfig& table, const TrackerParams& params) : table_(table), p_(params) {
  reset(0);
}

void Tracker::reset(std::uint64_t seed) {
  rng_.seed(seed);
  phase_.fill(Phase::Ready);
  figure_.fill(-1);
  aim_.fill(0.0);
}

void Tracker::act(const Observation& view, RodCommands& commands) {
  for (int i = 0; i < kRodsPerTeam; ++i) {
    RodRole role = static_cast<RodRole>(i);
    RodCommand& c = commands[i];
    c = RodCommand{};
    c.slide = view.rods[i].slide;
    double angle = view.rods[i].angle;
    if (!view.ball) {  // unseen: hold where we are, figures down
      phase_[i] = Phase::Ready;
      continue;
    }
    double dx = view.ball->x - rod_x(table_, Team::Robot, role);
    double y = view.ball->y;
    figure_[i] = figure_for(table_, role, y, figure_[i]);
    c.slide = slide_for(table_, role, figure_[i], y + aim_[i]);
    double miss = std::abs(figure_y(table_, role, figure_[i], view.rods[i].slide) - y);
    switch (phase_[i]) {
      case Phase::Ready:
        c.angle = 0;
        if (dx > 0 && dx < p_.strike_zone && miss < p_.aim_tolerance) {
          phase_[i] = Phase::WindUp;
          aim_[i] = std::normal_distribution<double>(0.0, p_.y_error)(rng_);
        }
        break;
      case Phase::WindUp:
        c.angle = p_.wind_up;
        if (angle <= p_.wind_up + 0.1) phase_[i] = Phase::Strike;
        break;
      case Phase::Strike:
        c.angle = p_.strike;
        if (angle >= p_.strike - 0.1) phase_[i] = Phase::Ready;
        break;
    }
  }
}

}  // namespace kicker
