// TableConfig: the constant description of the table (SPEC §1), loaded from
// configs/table.json. SI units. Robot-frame geometry only: the opponent's
// rods are the mirror image (x → −x, y → −y) of the robot's.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>

namespace kicker {

// the four rods of one team, ordered from its own goal (thesis Fig. 2.5)
enum class RodRole { Goalkeeper = 0, Defender = 1, Midfield = 2, Attacker = 3 };
inline constexpr int kRodsPerTeam = 4;
const char* rod_role_name(RodRole role);  // "goalkeeper", ...

enum class Team { Robot = 0, Opponent = 1 };

struct RodTypeConfig {
  double x = 0;                // rod axis x in the team's own frame (m)
  int figures = 1;             // figures on the rod
  double spacing = 0;          // distance between neighbouring figures (m)
  double travel = 0;           // slide range is [−travel, +travel] (m)
  double rod_mass = 0;         // the bar without figures (kg)
  double slide_speed = 0;      // motor limits (m/s, m/s²)
  double slide_accel = 0;
  double slide_force_max = 0;  // hardware force limit of the slide drive (N)
  double torque_max = 0;       // hardware torque limit of the rotary drive (N m)
};

struct TableConfig {
  struct Field {
    double length, width;          // playing field (m)
    double goal_width, goal_depth, goal_height;
    double wall_height, wall_thickness;
    // the raised border of a German "Soccer" table (SPEC §1), so that no
    // ball rests dead in a corner or against a side wall: in each corner a
    // ramp whose foot runs at 45° from beside the goal mouth to the side
    // wall, rising to corner_ramp_height in the corner; along each side wall
    // a strip side_strip_width wide rising to side_strip_height at the wall
    double corner_ramp_height;
    double side_strip_width, side_strip_height;
  } field{};
  // one of the ball's contact pairs (MJCF <pair>: nothing is mixed)
  struct Contact {
    int condim;                      // 3: sliding; 6: with torsional and rolling
    std::array<double, 3> friction;  // sliding, torsional, rolling
    std::array<double, 2> solref;    // timeconst, dampratio
    std::array<double, 3> solimp;    // impedance dmin, dmax, width (m)
  };
  struct Surface {
    double thickness;
    std::array<double, 4> rgba;
  } surface{};
  struct Ball {
    double radius, mass;
  } ball{};
  struct Rod {
    double axis_height, radius, length;
  } rod{};
  struct Figure {
    double mass;
    double foot_clearance;  // gap between a vertical foot and the surface (m)
    double top_offset;      // the leg starts this far below the rod axis (m)
    double thickness;       // foot and leg along x: the capsules' diameter (m)
    double width;           // foot along y, rounded ends included (m)
  } figure{};
  struct Contacts {
    Contact ball_field, ball_figure, ball_wall;
  } contacts{};
  std::array<RodTypeConfig, kRodsPerTeam> rods{};  // by RodRole
  struct Rotary {
    double speed, accel;  // rad/s, rad/s²
    // the torque a rotary drive applies per torque asked of it (its motor's
    // torque constant against the configured one); at most the rod's torque_max
    double torque_scale;
  } rotary{};
  struct Servo {
    double slide_bandwidth_hz, hinge_bandwidth_hz, damping_ratio;
    double slide_armature, hinge_armature;  // kg, kg m²
    double slide_damping, hinge_damping;    // N s/m, N m s/rad
  } servo{};
  struct Bands {
    double kickable;    // |dx| ≤ kickable: kick-able band
    double lock_outer;  // kickable < |dx| ≤ lock_outer: lock bands
  } bands{};
  struct Regions {
    double width;  // y-region width, five regions centred on y = 0
  } regions{};
  struct SpeedClasses {
    double still, slow, medium;  // upper bounds (m/s)
  } speed_classes{};
  // how a control cycle is stepped (SimTable): in slots of `timestep`;
  // a slot in which some figure can reach the ball (or the ball a wall) is
  // split into halves until neither closes more than max_approach in one
  // step, down to min_timestep
  enum class Schedule { Adaptive, Fine, Coarse };
  // "adaptive", "fine", "coarse"; nullopt for anything else
  static std::optional<Schedule> schedule_from_name(const std::string& name);
  struct Physics {
    double timestep, gravity;
    double impratio;  // friction-to-normal impedance ratio (elliptic cones)
    Schedule schedule;
    double min_timestep;  // s, timestep / 2^k
    double max_approach;  // m per step
    double margin;        // m added to every reach bound
    // free steps: while no figure can reach the ball, the ball is stepped
    // alone and the rods by their drives' equations (env/sim/free_axes.h)
    bool free_steps;
    // partial steps: while the figures of only some rods can reach the
    // ball, the ball and those rods are stepped as a model of their own and
    // the other rods by their drives' equations (env/sim/ball_world.h)
    bool partial_steps;
    // rest steps: a free step in which the ball is still (every component of
    // its velocity below rest_speed, m/s and rad/s, and of its acceleration
    // below rest_acceleration, m/s² and rad/s²) leaves the ball as it is
    bool rest_steps;
    double rest_speed, rest_acceleration;
    // MuJoCo's solver for free steps' ball world (the ball alone); every
    // other step keeps the table model's (Newton), and so does a CG ball
    // world while the ball is slower than newton_below (m/s, its centre's
    // and its surface's speed about it)
    enum class Solver { Newton, CG };
    Solver free_solver;
    double newton_below;
    // near pairs: the ball worlds test only the ball's pairs with world
    // geoms within near_pair_slack (m) of their margin (env/sim/near_pairs.h)
    bool near_pairs;
    double near_pair_slack;
    // limit worlds: in free and partial steps, a rod at a travel limit whose
    // figures cannot reach the ball steps alone in a model of its own (a
    // limit is a constraint FreeAxes leaves to MuJoCo) instead of making the
    // step the whole table's
    bool limit_worlds;
    // contact steps: of the rods whose figures can reach the ball in a
    // step, only those with a figure within contact_slack (m) of it at the
    // step's start step with the ball (MuJoCo makes a step's contacts then)
    bool contact_steps;
    double contact_slack;
  } physics{};
  struct Cameras {
    int below_width, below_height;
    double below_distance;      // under-table camera below the surface (m)
    double top_height, top_back;
    int offscreen_width, offscreen_height;
  } cameras{};

  const RodTypeConfig& rod_type(RodRole r) const { return rods[static_cast<int>(r)]; }
  // length of a leg from the rod axis to the end of its foot (m)
  double leg_length() const { return rod.axis_height - figure.foot_clearance; }
  // the foot capsule's radius, and its centre's distance from the rod axis (m)
  double foot_radius() const { return 0.5 * figure.thickness; }
  double foot_centre() const { return leg_length() - foot_radius(); }
  // the field's surface at (x, y) above the flat field: 0 but on a corner
  // ramp or a side strip (m)
  double raised(double x, double y) const;
  // |x| of a ball centre wholly behind a goal line (the line at L/2, plus
  // the ball's radius): a goal once inside the mouth, out of the camera's
  // field of view (m)
  double goal_line() const { return 0.5 * field.length + ball.radius; }
  // a ball at rest at (x, y): its centre's height (m)
  double rest_height(double x, double y) const { return ball.radius + raised(x, y); }

  // loads and validates; throws ConfigError naming the file and key
  static TableConfig load(const std::filesystem::path& file);
};

}  // namespace kicker
