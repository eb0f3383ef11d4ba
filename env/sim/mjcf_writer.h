// The MJCF of the table, generated from TableConfig: configs/table.json is
// the one source of truth for geometry, and assets/table.xml is this
// function's output (`kicker mjcf` writes it; a test proves they agree).
//
// Names in the model (used by SimTable and the renderer):
//   bodies/joints/actuators: "<team>_<role>", "<team>_<role>_slide",
//   "<team>_<role>_hinge" with team robot|opponent and role goalkeeper|
//   defender|midfield|attacker; free joint "ball"; sites "goal_robot" (the
//   robot's own goal, x < 0) and "goal_opponent"; cameras "below" (the
//   under-table camera, 384×288) and "top" (for people).
//
// Collisions: only the ball's pairs listed in <contact> are ever tested
// (collision="predefined", no broadphase): with the surface, the walls, the
// goals and every figure's foot and leg (two capsules: "<rod>_figure<i>"
// the foot, "<rod>_figure<i>_leg"), each pair with the parameters of its
// kind in configs/table.json "contacts" (ball–field, ball–figure, ball–wall).
#pragma once

#include <cstdint>
#include <string>

#include "kicker/env/world/geometry.h"
#include "kicker/env/world/table_config.h"

namespace kicker {

struct ServoGains {
  double kp, kv;  // N/m and N s/m (slide); N m/rad and N m s/rad (hinge)
};
// the PD gains of a rod's slide and hinge servo, from its inertia and the
// configured bandwidth and damping ratio
ServoGains slide_gains(const TableConfig& t, RodRole role);
ServoGains hinge_gains(const TableConfig& t, RodRole role);
// mass properties of a rod body (bar and figures), in the rod's frame
struct RodInertial {
  double mass;           // kg
  double com_z;          // centre of mass below the axis (m, < 0)
  double ixx, iyy, izz;  // about the centre of mass (kg m²)
  double hinge;          // about the rod axis, without armature (kg m²)
};
RodInertial rod_inertial(const TableConfig& t, RodRole role);
// the rotary inertia of a rod about its axis, figures and armature included
double hinge_inertia(const TableConfig& t, RodRole role);

// which part of the table: the whole table, or its ball world (the field,
// border, walls, goals and the ball with its pairs, a dense Jacobian, and
// the rods of `ball_world_rods` (bit k: robot rod k, opponent rod k − 4;
// none by default) with their pairs and actuators; SimTable's free and
// partial steps, env/sim/ball_world.h), or a rod world (the rods of
// `ball_world_rods` alone with their actuators: no ball and no contact
// pairs: a rod at a travel limit whose figures cannot reach the ball)
enum class MjcfPart { Table, BallWorld, RodWorld };
std::string table_mjcf(const TableConfig& t, MjcfPart part = MjcfPart::Table, std::uint32_t ball_world_rods = 0);

}  // namespace kicker
