#include "kicker/env/sim/mjcf_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace kicker {

namespace {

// fixed, locale-free number formatting so the output is stable
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  std::string s = buf;
  return s == "-0" ? "0" : s;
}
template <typename... T>
std::string nums(T... v) {
  std::string s;
  ((s += (s.empty() ? "" : " ") + num(v)), ...);
  return s;
}
template <std::size_t N>
std::string nums(const std::array<double, N>& a) {
  std::string s;
  for (double v : a) s += (s.empty() ? "" : " ") + num(v);
  return s;
}

// a ball contact pair with its own parameters (configs/table.json
// "contacts"): MuJoCo's mixing rules would otherwise spread the ball's
// bouncy damping ratio and the largest friction into every contact
void contact_pair(std::ostringstream& o, const std::string& geom, const TableConfig::Contact& c) {
  o << "    <pair geom1=\"" << geom << "\" geom2=\"ball\" condim=\"" << c.condim << "\" friction=\""
    << nums(c.friction[0], c.friction[0], c.friction[1], c.friction[2], c.friction[2]) << "\" solref=\""
    << nums(c.solref) << "\" solimp=\"" << nums(c.solimp) << "\"/>\n";
}

// a figure: a leg capsule from top_offset below the axis to the foot's
// centre, and the foot, a capsule along the rod whose end is leg_length()
// below the axis (positions relative to the rod axis, z < 0)
struct Leg {
  double top_z, foot_z;   // the leg capsule's segment (centres)
  double foot_half;       // the foot capsule's half-length along y (segment)
  double half_height, centre_z;  // the figure as a block, for its inertia
};
Leg leg(const TableConfig& t) {
  Leg l;
  l.top_z = -t.figure.top_offset;
  l.foot_z = -t.foot_centre();
  l.foot_half = 0.5 * (t.figure.width - t.figure.thickness);
  l.half_height = 0.5 * (t.leg_length() - t.figure.top_offset);
  l.centre_z = -(t.figure.top_offset + l.half_height);
  return l;
}

ServoGains gains(double inertia, double bandwidth_hz, double zeta) {
  double w = 2 * std::numbers::pi * bandwidth_hz;
  return {inertia * w * w, 2 * zeta * inertia * w};
}

struct P3 {
  double x, y, z;
};

void box(std::ostringstream& o, const std::string& name, double cx, double cy, double cz,
         double hx, double hy, double hz, const char* cls) {
  o << "    <geom name=\"" << name << "\" class=\"" << cls << "\" type=\"box\" pos=\""
    << nums(cx, cy, cz) << "\" size=\"" << nums(hx, hy, hz) << "\"/>\n";
}

}  // namespace

RodInertial rod_inertial(const TableConfig& t, RodRole role) {
  const RodTypeConfig& r = t.rod_type(role);
  Leg l = leg(t);
  const double m = t.figure.mass, a = t.figure.thickness, b = t.figure.width, c = 2 * l.half_height;
  const double R = t.rod.radius, len = t.rod.length, M = r.rod_mass;
  // about the rod axis origin: the bar (a cylinder along y) plus each figure
  double ixx = M * (3 * R * R + len * len) / 12, iyy = 0.5 * M * R * R, izz = ixx;
  for (int f = 0; f < r.figures; ++f) {
    double y = figure_y(t, role, f, 0.0), z = l.centre_z;
    ixx += m * (b * b + c * c) / 12 + m * (y * y + z * z);
    iyy += m * (a * a + c * c) / 12 + m * z * z;
    izz += m * (a * a + b * b) / 12 + m * y * y;
  }
  RodInertial in;
  in.mass = M + r.figures * m;
  in.com_z = r.figures * m * l.centre_z / in.mass;
  // parallel axis theorem to the centre of mass (0, 0, com_z)
  in.ixx = ixx - in.mass * in.com_z * in.com_z;
  in.iyy = iyy - in.mass * in.com_z * in.com_z;
  in.izz = izz;
  in.hinge = iyy;
  return in;
}

double hinge_inertia(const TableConfig& t, RodRole role) {
  return rod_inertial(t, role).hinge + t.servo.hinge_armature;
}

ServoGains slide_gains(const TableConfig& t, RodRole role) {
  return gains(rod_inertial(t, role).mass + t.servo.slide_armature, t.servo.slide_bandwidth_hz, t.servo.damping_ratio);
}

ServoGains hinge_gains(const TableConfig& t, RodRole role) {
  return gains(hinge_inertia(t, role), t.servo.hinge_bandwidth_hz, t.servo.damping_ratio);
}

std::string table_mjcf(const TableConfig& t, MjcfPart part, std::uint32_t ball_world_rods) {
  const bool rods = part == MjcfPart::Table;
  const bool rod_world = part == MjcfPart::RodWorld;  // no ball, no pairs
  // the rods written: every one in the table, those of the mask in a ball world
  auto has_rod = [&](Team team, int i) {
    return rods || ((ball_world_rods >> (static_cast<int>(team) * kRodsPerTeam + i)) & 1u) != 0;
  };
  const double L = t.field.length, W = t.field.width, wt = t.field.wall_thickness;
  const double wh = t.field.wall_height, gw = t.field.goal_width, gd = t.field.goal_depth;
  const double gh = t.field.goal_height, r = t.ball.radius;
  std::ostringstream o;
  // every geom the ball collides with, in the order written
  const TableConfig::Contact& wall = t.contacts.ball_wall;
  const TableConfig::Contact& figure = t.contacts.ball_figure;
  std::vector<std::pair<std::string, TableConfig::Contact>> partners;

  o << "<!-- Generated by `kicker mjcf` from configs/table.json. Do not edit by hand:\n"
       "     change the config and regenerate (a test fails when they disagree). -->\n";
  o << "<mujoco model=\"" << (rods ? "kicker_table" : rod_world ? "kicker_rod_world" : "kicker_ball_world") << "\">\n";
  // Euler (semi-implicit, joint damping implicit): MuJoCo 2.2.2's implicit
  // integrator costs ~10 µs a step here; the servo gains keep ω·dt ≤ 0.5
  // (see servo in configs/table.json), where explicit PD damping is stable.
  // Contact parameters live on the listed pairs only (configs/table.json
  // "contacts"); geoms carry none.
  // collision="predefined": only the listed ball pairs are ever tested (the
  // broadphase cost ~20% of a step); sparse Jacobian: the tree is 9 bodies
  // with at most 6 dofs each (the ball world's one body of 6, dense).
  o << "  <compiler angle=\"radian\" autolimits=\"true\"/>\n";
  o << "  <option timestep=\"" << num(t.physics.timestep) << "\" integrator=\"Euler\" cone=\"elliptic\" impratio=\"" << num(t.physics.impratio) << "\" collision=\"predefined\" jacobian=\"" << (rods ? "sparse" : "dense") << "\" gravity=\""
    << nums(0.0, 0.0, -t.physics.gravity) << "\"/>\n";
  o << "  <visual>\n    <global offwidth=\"" << t.cameras.offscreen_width << "\" offheight=\""
    << t.cameras.offscreen_height << "\"/>\n    <quality shadowsize=\"0\"/>\n  </visual>\n";

  // contact filtering (also in force should collision ever be "all"): ball
  // contype 1; static world contype 2; figures contype 4; everything's
  // conaffinity 1, so only pairs with the ball collide
  o << "  <default>\n";
  o << "    <default class=\"world\">\n      <geom contype=\"2\" conaffinity=\"1\" rgba=\"0.45 0.3 0.18 1\"/>\n"
       "    </default>\n";
  o << "    <default class=\"figure\">\n      <geom contype=\"4\" conaffinity=\"1\"/>\n    </default>\n";
  o << "  </default>\n";

  o << "  <worldbody>\n";
  o << "    <light name=\"top\" pos=\"0 0 2\" dir=\"0 0 -1\" directional=\"true\" diffuse=\"0.6 0.6 0.6\"/>\n";
  o << "    <light name=\"below\" pos=\"0 0 -1\" dir=\"0 0 1\" directional=\"true\" diffuse=\"0.5 0.5 0.5\"/>\n";

  // playing surface, extended under both goals
  double sx = L / 2 + gd + wt;
  o << "    <geom name=\"surface\" class=\"world\" type=\"plane\" pos=\"0 0 0\" size=\""
    << nums(sx, W / 2 + wt, t.surface.thickness / 2) << "\" rgba=\"" << nums(t.surface.rgba) << "\"/>\n";
  partners.emplace_back("surface", t.contacts.ball_field);
  // field lines (visual)
  o << "    <site name=\"centre_line\" type=\"box\" pos=\"0 0 0.0005\" size=\""
    << nums(0.002, W / 2, 0.0005) << "\" rgba=\"1 1 1 0.6\"/>\n";

  // the raised border (TableConfig::raised): each slope is the top face of
  // a thin box tilted about its foot line, the rest of the box under the
  // field or behind a wall; ball-field contact, as the field's. Collision
  // only (group 3, not drawn): the camera below sees the ball through them
  // as through the field.
  auto slope = [&](const std::string& n, P3 foot_mid, P3 along, P3 uphill, double half_along,
                   double run, double rise) {
    const double len = std::hypot(run, rise), c = run / len, sn = rise / len;
    const P3 v{uphill.x * c, uphill.y * c, sn};        // up the slope
    const P3 w{-uphill.x * sn, -uphill.y * sn, c};     // the face's normal
    const double hv = 0.5 * (run + wt) / c;  // past the corner, into the wall
    const double hw = 0.5 * t.surface.thickness;
    const P3 p{foot_mid.x + v.x * hv - w.x * hw, foot_mid.y + v.y * hv - w.y * hw, v.z * hv - w.z * hw};
    o << "    <geom name=\"" << n << "\" class=\"world\" type=\"box\" group=\"3\" pos=\"" << nums(p.x, p.y, p.z)
      << "\" size=\"" << nums(half_along, hv, hw) << "\" xyaxes=\"" << nums(along.x, along.y, along.z, v.x, v.y, v.z)
      << "\" rgba=\"" << nums(t.surface.rgba) << "\"/>\n";
    partners.emplace_back(n, t.contacts.ball_field);
  };
  const double seg = (W - gw) / 2;  // an end wall beside the mouth
  const double rs = std::numbers::sqrt2 / 2;
  for (int e : {-1, 1})
    for (int s : {-1, 1}) {
      // foot from (e L/2, s gw/2) to (e (L/2 − seg), s W/2); uphill towards the corner;
      // along chosen so that along × uphill points up
      const P3 uphill{e * rs, s * rs, 0};
      const P3 along{s * rs, -e * rs, 0};
      const P3 mid{e * (L / 2 - seg / 2), s * (gw / 2 + seg / 2), 0};
      slope(std::string("ramp_") + (e < 0 ? "robot" : "opponent") + (s > 0 ? "_left" : "_right"), mid, along,
            uphill, seg * rs, seg * rs, t.field.corner_ramp_height);
    }
  for (int s : {-1, 1}) {
    const double sw = t.field.side_strip_width;
    slope(std::string("strip_") + (s > 0 ? "left" : "right"), {0.0, s * (W / 2 - sw), 0}, {s * 1.0, 0, 0},
          {0, s * 1.0, 0}, L / 2, sw, t.field.side_strip_height);
  }

  // side walls and the goals' back walls are planes (cheap to collide, and
  // the ball can never get behind them); the rest are boxes with small
  // bounding spheres, so their pair tests stop there away from the goals
  for (int s : {-1, 1}) {
    std::string n = s > 0 ? "wall_left" : "wall_right";
    o << "    <geom name=\"" << n << "\" class=\"world\" type=\"plane\" pos=\"" << nums(0.0, s * W / 2, wh / 2)
      << "\" zaxis=\"" << nums(0.0, -s * 1.0, 0.0) << "\" size=\"" << nums(L / 2 + gd, wh / 2, 0.01) << "\"/>\n";
    partners.emplace_back(n, wall);
    o << "    <site name=\"" << n << "_visual\" type=\"box\" pos=\"" << nums(0.0, s * (W / 2 + wt / 2), wh / 2)
      << "\" size=\"" << nums(L / 2 + wt, wt / 2, wh / 2) << "\" rgba=\"0.45 0.3 0.18 1\"/>\n";
  }
  // end walls beside the goal mouths, crossbars above them, and goal boxes
  for (int e : {-1, 1}) {
    std::string end = e < 0 ? "robot" : "opponent";
    double ex = e * (L / 2 + wt / 2);
    for (int s : {-1, 1}) {
      std::string n = "end_" + end + (s > 0 ? "_left" : "_right");
      box(o, n, ex, s * (gw / 2 + seg / 2), wh / 2, wt / 2, seg / 2, wh / 2, "world");
      partners.emplace_back(n, wall);
    }
    box(o, "crossbar_" + end, ex, 0.0, (gh + wh) / 2, wt / 2, gw / 2, (wh - gh) / 2, "world");
    partners.emplace_back("crossbar_" + end, wall);
    double gx = e * (L / 2 + gd / 2);
    for (int s : {-1, 1}) {
      std::string n = "goal_" + end + (s > 0 ? "_left" : "_right");
      box(o, n, gx, s * (gw / 2 + wt / 2), gh / 2, gd / 2, wt / 2, gh / 2, "world");
      partners.emplace_back(n, wall);
    }
    o << "    <geom name=\"goal_" << end << "_back\" class=\"world\" type=\"plane\" pos=\""
      << nums(e * (L / 2 + gd), 0.0, gh / 2) << "\" zaxis=\"" << nums(-e * 1.0, 0.0, 0.0) << "\" size=\""
      << nums(gw / 2 + wt, gh / 2, 0.01) << "\"/>\n";
    partners.emplace_back("goal_" + end + "_back", wall);
    // the goal volume: the whole ball behind the goal line
    double vx0 = t.goal_line(), vx1 = L / 2 + gd;
    o << "    <site name=\"goal_" << end << "\" type=\"box\" pos=\"" << nums(e * (vx0 + vx1) / 2, 0.0, gh / 2)
      << "\" size=\"" << nums((vx1 - vx0) / 2, gw / 2, gh / 2) << "\" rgba=\""
      << (e < 0 ? "0.2 0.3 1 0.15" : "1 0.25 0.2 0.15") << "\"/>\n";
  }

  // cameras: under the table looking up, and above for people
  {
    double aspect = double(t.cameras.below_width) / t.cameras.below_height;
    double d = t.cameras.below_distance, margin = 0.03;
    double tan_v = std::max((L / 2 + margin) / d / aspect, (W / 2 + margin) / d);
    double fovy = 2 * std::atan(tan_v) * 180 / std::numbers::pi;
    o << "    <camera name=\"below\" pos=\"" << nums(0.0, 0.0, -d) << "\" xyaxes=\"1 0 0 0 -1 0\" fovy=\""
      << num(fovy) << "\"/>\n";
    double b = t.cameras.top_back, h = t.cameras.top_height, n = std::hypot(b, h);
    o << "    <camera name=\"top\" pos=\"" << nums(0.0, -b, h) << "\" xyaxes=\"" << nums(1.0, 0.0, 0.0, 0.0, h / n, b / n)
      << "\" fovy=\"45\"/>\n";
  }

  // ball
  if (!rod_world) {
    o << "    <body name=\"ball\" pos=\"" << nums(0.0, 0.0, r) << "\">\n      <freejoint name=\"ball\"/>\n";
    o << "      <geom name=\"ball\" type=\"sphere\" size=\"" << num(r) << "\" mass=\"" << num(t.ball.mass)
      << "\" contype=\"1\" conaffinity=\"1\" rgba=\"1 0.95 0.8 1\"/>\n    </body>\n";
  }

  // rods: slide along the team's +y, hinge positive towards the team's forward
  Leg lg = leg(t);
  for (Team team : {Team::Robot, Team::Opponent}) {
    double m = team == Team::Robot ? 1.0 : -1.0;
    const char* tn = team == Team::Robot ? "robot" : "opponent";
    const char* colour = team == Team::Robot ? "0.15 0.35 0.9 1" : "0.85 0.15 0.12 1";
    for (int i = 0; i < kRodsPerTeam; ++i) {
      if (!has_rod(team, i)) continue;
      RodRole role = static_cast<RodRole>(i);
      const RodTypeConfig& rc = t.rod_type(role);
      std::string name = std::string(tn) + "_" + rod_role_name(role);
      o << "    <body name=\"" << name << "\" pos=\"" << nums(rod_x(t, team, role), 0.0, t.rod.axis_height)
        << "\">\n";
      o << "      <joint name=\"" << name << "_slide\" type=\"slide\" axis=\"" << nums(0.0, m, 0.0)
        << "\" range=\"" << nums(-rc.travel, rc.travel) << "\" armature=\"" << num(t.servo.slide_armature)
        << "\" damping=\"" << num(t.servo.slide_damping) << "\"/>\n";
      o << "      <joint name=\"" << name << "_hinge\" type=\"hinge\" axis=\"" << nums(0.0, -m, 0.0)
        << "\" armature=\"" << num(t.servo.hinge_armature) << "\" damping=\"" << num(t.servo.hinge_damping)
        << "\"/>\n";
      // the bar and every figure in one explicit inertial (see rod_inertial)
      RodInertial in = rod_inertial(t, role);
      o << "      <inertial pos=\"" << nums(0.0, 0.0, in.com_z) << "\" mass=\"" << num(in.mass) << "\" diaginertia=\""
        << nums(in.ixx, in.iyy, in.izz) << "\"/>\n";
      // visuals are sites: they never enter collision detection
      o << "      <site name=\"" << name << "_bar\" type=\"cylinder\" pos=\"0 0 0\" zaxis=\"0 1 0\" size=\""
        << nums(t.rod.radius, t.rod.length / 2) << "\" rgba=\"0.7 0.7 0.72 1\"/>\n";
      o << "      <site name=\"" << name << "_handle\" type=\"cylinder\" pos=\"" << nums(0.0, -m * (t.rod.length / 2 - 0.05), 0.0)
        << "\" zaxis=\"0 1 0\" size=\"" << nums(2.2 * t.rod.radius, 0.05) << "\" rgba=\"0.1 0.1 0.1 1\"/>\n";
      for (int f = 0; f < rc.figures; ++f) {
        double fy = m * figure_y(t, role, f, 0.0);
        std::string fn = name + "_figure" + std::to_string(f);
        const double fr = t.foot_radius();
        o << "      <geom name=\"" << fn << "\" class=\"figure\" type=\"capsule\" fromto=\""
          << nums(0.0, fy - lg.foot_half, lg.foot_z, 0.0, fy + lg.foot_half, lg.foot_z) << "\" size=\"" << num(fr)
          << "\" rgba=\"" << colour << "\"/>\n";
        partners.emplace_back(fn, figure);
        o << "      <geom name=\"" << fn << "_leg\" class=\"figure\" type=\"capsule\" fromto=\""
          << nums(0.0, fy, lg.top_z, 0.0, fy, lg.foot_z) << "\" size=\"" << num(fr) << "\" rgba=\"" << colour
          << "\"/>\n";
        partners.emplace_back(fn + "_leg", figure);
        // the foot's front and back are flat above its centre, as a real
        // foot's are above the rounded toe: an upright capsule at each end
        // of the foot, from its centre up one foot thickness. Without them
        // a ball a few mm off the field meets the foot capsule's curve below
        // the ball's centre and is thrown upwards
        for (int side = 0; side < 2; ++side) {
          const double sy = fy + (side == 0 ? -lg.foot_half : lg.foot_half);
          const std::string sn = fn + "_side" + std::to_string(side);
          o << "      <geom name=\"" << sn << "\" class=\"figure\" type=\"capsule\" fromto=\""
            << nums(0.0, sy, lg.foot_z, 0.0, sy, lg.foot_z + t.figure.thickness) << "\" size=\"" << num(fr)
            << "\" rgba=\"" << colour << "\"/>\n";
          partners.emplace_back(sn, figure);
        }
        o << "      <site name=\"" << fn << "_head\" type=\"sphere\" pos=\"" << nums(0.0, fy, 0.022)
          << "\" size=\"0.012\" rgba=\"" << colour << "\"/>\n";
      }
      o << "    </body>\n";
    }
  }
  o << "  </worldbody>\n";

  // the ball's contacts: the only collisions in the model
  if (rod_world) partners.clear();
  if (!partners.empty()) {
    o << "  <contact>\n";
    for (const auto& [name, c] : partners) contact_pair(o, name, c);
    o << "  </contact>\n";
  }

  // a ball world's arena sized to what it can hold: a sphere touches each
  // partner at one point at most, a contact takes condim constraint rows (an
  // elliptic cone; a pyramid 2 (condim − 1)), a rod's slide limit one.
  // MuJoCo's default, sized for 500 rows, is a 10 MB arena that mj_makeData
  // zeroes for every world built (up to 55 ms each, most of it page faults)
  if (!rods) {
    int rows = 0, limits = 0;
    for (const auto& partner : partners) rows += 2 * partner.second.condim;  // a pyramid: 2 (condim − 1)
    for (Team team : {Team::Robot, Team::Opponent})
      for (int i = 0; i < kRodsPerTeam; ++i) limits += has_rod(team, i);
    o << "  <size njmax=\"" << rows + limits << "\" nconmax=\"" << std::max<std::size_t>(partners.size(), 1) << "\"/>\n";
  }
  if (!rods && ball_world_rods == 0) {
    o << "</mujoco>\n";
    return o.str();
  }
  // actuators: PD servos on the motor model's reference; the force/torque
  // ranges are the drives' hardware limits
  o << "  <actuator>\n";
  for (Team team : {Team::Robot, Team::Opponent}) {
    const char* tn = team == Team::Robot ? "robot" : "opponent";
    for (int i = 0; i < kRodsPerTeam; ++i) {
      if (!has_rod(team, i)) continue;
      RodRole role = static_cast<RodRole>(i);
      const RodTypeConfig& rc = t.rod_type(role);
      std::string name = std::string(tn) + "_" + rod_role_name(role);
      ServoGains s = slide_gains(t, role), h = hinge_gains(t, role);
      o << "    <general name=\"" << name << "_slide\" joint=\"" << name << "_slide\" gainprm=\"" << num(s.kp)
        << "\" biastype=\"affine\" biasprm=\"" << nums(0.0, -s.kp, -s.kv) << "\" forcerange=\""
        << nums(-rc.slide_force_max, rc.slide_force_max) << "\"/>\n";
      o << "    <general name=\"" << name << "_hinge\" joint=\"" << name << "_hinge\" gainprm=\"" << num(h.kp)
        << "\" biastype=\"affine\" biasprm=\"" << nums(0.0, -h.kp, -h.kv) << "\" forcerange=\""
        << nums(-rc.torque_max, rc.torque_max) << "\"/>\n";
    }
  }
  o << "  </actuator>\n</mujoco>\n";
  return o.str();
}

}  // namespace kicker
