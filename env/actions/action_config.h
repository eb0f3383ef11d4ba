// ActionConfig: every parameter of the atomic actions (configs/actions.json),
// in SI units. The thesis measured its lock angles and band positions by
// hand per figure (§3.1); here they are calibrated once against the
// simulated table and kept in one file.
#pragma once

#include <array>
#include <filesystem>
#include <utility>
#include <vector>

#include "kicker/env/world/json_config.h"
#include "kicker/env/world/table_config.h"

namespace kicker {

// every parameter, in sections of doubles only (ActionConfig patches them
// per rod as an array of doubles)
struct ActionParams {
  // moving and turning without touching the ball (LockSlow, Touch, kicks)
  struct Motion {
    double aside = 0.06;      // move a figure this far from the ball's y before turning (m)
    double clear_y = 0.04;    // |figure y − ball y| above this: a turn cannot touch the ball (m)
    double low_zone = 1.0;    // |angle| (mod 2π) below this: the foot is low enough to touch (rad)
    double aligned = 0.006;   // figure y within this of its target: arrived (m)
    double turned = 0.1;      // angle within this of its target: arrived (rad)
  } motion;
  struct Angles {
    double raised = 1.2;      // pre-turned: a ball in the lock band rolls under the foot (rad)
    double up = 1.5708;       // figures horizontal: the ball passes under (Clear) (rad)
  } angles;
  struct Block {
    double horizon = 1.0;     // predict the ball's y at the rod if it arrives within this (s)
    double soft_torque = 0.05;// SoftBlock's rotary torque limit (N m)
  } block;
  // LockFast and LockSlow: pre-turn, then press the ball onto the surface
  struct Lock {
    double point = 0.0325;    // |dx| where the press should meet the ball (m)
    double slow_point = 0.0325; // LockFast: ... a ball rolling in slower than slow_below (m)
    double slow_below = 0.9;  // m/s
    double ready_angle = 1.1; // LockFast's pre-turn: just high enough for the ball to pass under (rad)
    double contact_margin = 0.1; // full-torque descent until this far above the contact angle (rad)
    double hover = 0.05;      // ... aiming to stop this far above it (rad)
    double press_angle = 0.3; // target angle of the press, below the contact angle (rad)
    double press_speed = 30;  // rotary speed of the press (rad/s)
    double torque = 0.1;      // torque limit while pressing (N m)
    double lead_time = 0.02;  // LockFast's turn reaches the hover this long before the ball reaches `point` (s)
    double slow_lead = 0.15;  // LockSlow: aim the figure at the ball's y this far ahead (s)
    double slow_y_tolerance = 0.006; // LockSlow presses once the figure is this near that y (m)
    double lift_speed = 5;    // passes lift the pressing figure off the ball this slowly (rad/s)
    // LockFast turns down at most this fast (thesis §3.1: slow enough that
    // the turn takes longer than a cycle, so that the command goes out at the
    // first chance and the turn is timed to the ball's arrival)
    double turn_speed = 100;  // rad/s
    double turn_accel = 1450; // rad/s²
  } lock;
  // kicks: wind up behind the ball, swing through it
  struct Kick {
    double wind_angle = 1.2;  // wound up at −wind_angle (rad)
    double follow_angle = 1.2;// swing to +follow_angle (rad)
    double side_offset = 0.01;// Left/Right: figure y this far beside the ball's y (m)
    double lift_speed = 3;    // a figure pinning the ball lifts off it this slowly first (rad/s)
    double lift_margin = 0.02;// ... with a torque limit this far above what holds the
                              // figures against gravity (N m)
    double fast_speed = 100, fast_torque = 3.0;  // rad/s, N m
    double slow_speed = 20, slow_torque = 0.6;
  } kick;
  // the press of a locked pass while it moves, chosen by the locked ball's
  // |dx| at the start (thesis 3.3's three motor currents): torque_near
  // below `near`, torque_mid below `far`, torque_far beyond (m, N m)
  struct PressByDistance {
    double near = 0, far = 0;
    double torque_near = 0, torque_mid = 0, torque_far = 0;
    double torque(double dx) const { return dx < near ? torque_near : dx < far ? torque_mid : torque_far; }
  };
  struct PassLongBack {
    double distance = 0.11;   // the locking figure moves this far (m)
    double speed = 0.15, accel = 0.6;  // m/s, m/s²
    // low near the axis (a strong press kicks the ball away) and higher
    // farther out (a weak one lets it slip); the loader requires
    // torque_near <= torque_mid <= torque_far
    PressByDistance press{0.028, 0.036, 0.05, 0.1, 0.2};
    double angle = 0.3;       // target angle while moving, below the contact angle (rad)
  } pass_long_back;
  struct PassShortBack {
    double distance = 0.06, speed = 0.05, accel = 0.3;
    // the toe rests on the ball at the angle the ball's distance sets, so a
    // nearer ball is squeezed back harder, a farther one needs more torque
    PressByDistance press{0.046, 0.05, 0.2, 0.2, 0.2};
    double angle = 0.3;       // target angle while moving (rad)
    double release = 0.03;    // the ball this much further behind the figure than at the start: it is out, lift (m)
  } pass_short_back;
  struct PassParallel {
    double distance = 0.06;   // figure travel while pressing (m)
    double lift_after = 0.035;// lift the figure after this much travel (m)
    double speed = 0.3, accel = 2.0;
    double torque = 0.1;
    double drift = 0.008;     // |dx| grew by more than this: the ball drifted (m)
    double drift_delay = 0.04;// then lift this much later (s)
    double escape = 0.05;     // then run on sideways this far off the ball before lifting (m, 0 = lift at once)
    double slip_offset = 0.008;// the figure ran this far ahead of the ball: lift before its edge slips (m)
    double angle = 0.3;       // target angle while moving (rad)
  } pass_parallel;
  struct Touch {
    double gap = 0.004;       // start the push this far from the ball's side (m)
    double distance = 0.05;   // push this far past first contact (m)
    double speed = 0.12, accel = 1.0;  // m/s, m/s²
    double turn = 0.3;        // kick-able band: turn the leg this much while pushing (rad)
    double turn_speed = 1.0;  // ... at this speed (rad/s)
  } touch;
};

struct ActionConfig : ActionParams {
  // the parameters one rod plays: these, with the keys the file's "rods"
  // object sets for that rod ({"midfield": {"lock": {"torque": 0.6}}}).
  // Actions keep this copy, so a change made to the shared values before an
  // action is built (a scripted opponent's kick speeds) reaches every rod,
  // and the rod's own keys still win.
  ActionConfig for_rod(RodRole rod) const;

  static ActionConfig load(const std::filesystem::path& file);
  static ActionConfig read(const JsonConfig::Node& node);

 private:
  // per rod: (index of a double in ActionParams, value) set by "rods"
  std::array<std::vector<std::pair<std::size_t, double>>, kRodsPerTeam> rod_keys_{};
};

}  // namespace kicker
