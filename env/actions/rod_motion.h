// Rod motion helpers shared by the atomic actions: aiming a figure at a y,
// choosing which way to turn, and the "move aside, turn, move back"
// manoeuvre of LockSlow, Touch and the kicks (thesis §3.1, Fig. 3.4): a
// turn whose foot would sweep through the ball, or whose oscillation around
// the target could touch it, is done with the figure moved aside in y.
#pragma once

#include "kicker/env/actions/action_config.h"
#include "kicker/env/world/rod_command.h"
#include "kicker/env/world/world_model.h"

namespace kicker {

// a command that holds the rod where it is (DoNothing)
RodCommand hold_command(const WorldModel& world, RodRole rod);
// the slide that puts `figure` at y (clamped to the travel)
double slide_to(const WorldModel& world, RodRole rod, int figure, double y);
// the figure's y if the rod were at `slide`
double figure_y_at(const WorldModel& world, RodRole rod, int figure, double slide);

// the unwrapped angle ≡ target (mod 2π) first reached from `from` turning
// in `direction` (+1 or −1); `from` itself when it already is the target
double angle_ahead(double from, double target, int direction);
// the unwrapped angle ≡ target (mod 2π) nearest to `from`
double angle_nearest(double from, double target);
// whether turning from `a` to `b` can sweep the foot through a ball under
// the rod: the turn passes the vertical, or ends low (|b mod 2π| < low_zone)
bool sweeps_low(double a, double b, double low_zone);

// a turn (or move) of `distance` from rest to rest under a trapezoid
// profile of top speed `speed` and acceleration `accel`: its duration, and
// the top speed that makes it last `duration` (at most `speed`; `speed`
// itself when even that is too slow)
double profile_time(double distance, double speed, double accel);
double profile_speed_for(double distance, double duration, double speed, double accel);

// the angle (towards the ball's side, ≥ 0) at which a descending leg
// first touches a ball at |dx| from the axis
double contact_angle(const TableConfig& table, double dx);

// the ball is within reach of the rod's feet in x and a figure is at its y
bool figure_over_ball(const WorldModel& world, RodRole rod, int figure, double clear_y);

// "move aside, turn, move back": brings `figure` to (y, angle) without the
// foot touching the ball on the way. Call every cycle with the same target
// (or a moving y); it returns true once the figure is there. aside_side
// (+1/−1) forces the side of the ball the figure waits on; 0 = its own side.
// Any figure of the rod standing over the ball makes the turn risky: a
// neighbour of the acting figure is moved aside instead, to the side of the
// ball it ends on at the target. A raised figure whose way to the target
// passes the ball moves there first and turns at the target.
class SafeTurn {
 public:
  void reset() { phase_ = Phase::Start; }
  bool tick(const WorldModel& world, const ActionConfig& config, RodRole rod, int figure,
            double y, double angle, RodCommand& command, int aside_side = 0);

 private:
  enum class Phase { Start, Aside, Turn, Back, There };
  Phase phase_ = Phase::Start;
  double aside_slide_ = 0;  // the slide of the Aside phase
  double angle_ = 0;
  bool risky_ = false;
};

}  // namespace kicker
