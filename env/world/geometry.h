// Geometry of the table in the world frame of SPEC §1 (origin at the centre,
// x towards the opponent's goal, y along the rods, left = +y): rod positions,
// figure positions for a slide value, the bands and y-regions of a ball
// position, speed classes, and the robot/opponent mirror.
#pragma once

#include <array>
#include <optional>

#include "kicker/env/world/table_config.h"

namespace kicker {

struct Vec2 {
  double x = 0, y = 0;
};

// the opponent's own frame is the robot's rotated by π about z
inline Vec2 mirror(Vec2 p) { return {-p.x, -p.y}; }

// rod axis x in the world frame
double rod_x(const TableConfig& t, Team team, RodRole role);
// y of figure i (0 = most negative y in the team's frame) at slide value s,
// in the team's own frame
double figure_y(const TableConfig& t, RodRole role, int figure, double slide);
// the figure whose reachable interval [y−travel, y+travel] is nearest to y,
// preferring `preferred` when it can reach y (no oscillation under noise)
int figure_for(const TableConfig& t, RodRole role, double y, int preferred = -1);
// the slide value that puts figure i at y, clamped to the rod's travel
double slide_for(const TableConfig& t, RodRole role, int figure, double y);

// the y interval {lo, hi} of the ball's centre that the rod's figures cover
// over their travel, inside the side walls, narrowed by `margin` at both
// ends (the team's own frame)
std::array<double, 2> figures_y_reach(const TableConfig& t, RodRole role, double margin = 0.0);

// the largest |ball x − rod x| at which a figure can still touch the ball:
// a foot swung to the height of the ball's centre, plus half the foot and
// the ball's radius
double rod_reach(const TableConfig& t);

// where a ball is relative to a rod axis, in the rod team's frame (thesis §3.1)
enum class Band { None, NegativeLock, Kickable, PositiveLock };
const char* band_name(Band b);
// dx = ball x − rod x in the team's own frame (positive = ahead of the rod)
Band band_of(const TableConfig& t, double dx);

// the five y-regions of Fig. 5.3 (the goalkeeper has Left0, Middle, Right0)
enum class Region { Right1 = 0, Right0 = 1, Middle = 2, Left0 = 3, Left1 = 4 };
const char* region_name(Region r);
// region of y in the team's own frame; the goalkeeper's outer regions fold
// into Left0 / Right0; nullopt when y is off the field
std::optional<Region> region_of(const TableConfig& t, RodRole role, double y);

// ball speed classes (SPEC §1)
enum class SpeedClass { Still, Slow, Medium, Fast };
const char* speed_class_name(SpeedClass c);
SpeedClass speed_class(const TableConfig& t, double speed);

}  // namespace kicker
