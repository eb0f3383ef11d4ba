// AxisMotion: what one emulated drive asks of its simulated axis for one
// control period, in SI at the rod (m or rad, N or N·m): the target and
// limits the simulator's drive model (env/sim/motor_model.h: a trapezoidal
// reference tracked by a force-limited PD servo) is given so that the rod
// moves as the real drive would move it.
//
//   csp: the drive interpolates linearly between consecutive setpoints, so
//        the rod passes the new setpoint at the period's end at the
//        interpolation speed v = Δ/T. The sim's profile brakes to stop at
//        its target, so the target is put beyond the setpoint by the braking
//        distance v²/2a and the speed capped at |v| (plus, unless the
//        setpoints slow down, what makes up a lag of the rod behind the
//        previous setpoint), within 0x607F; acceleration 0x60C5. The sim's
//        model accelerates at most at table.json's limit, while the master's
//        profile (integrated per cycle) asks up to twice that in a period's
//        step, so a rod speeding up trails its setpoints by up to about
//        v·T/2 and reaches them as they level off, without overshoot.
//   pp:  the drive's own profile: target 0x607A (at the last new
//        set-point), speed 0x6081/0x607F, acceleration 0x6083/0x60C5.
//   Quick stop active: braking with 0x6085 to rest at the stopping point
//        latched when the quick stop began.
//   power stage off (any other state): the rod holds where it is.
// The force/torque limit is the max current 0x6073 · 0x6075 times the
// axis's force_per_amp, in every state.
#pragma once

#include "kicker/hardware/drives/drive_config.h"
#include "kicker/hardware/drives/fake_cia402_drive.h"

namespace kicker {

struct AxisMotion {
  double target = 0;  // m or rad
  double speed = 0;   // m/s or rad/s
  double accel = 0;   // m/s² or rad/s²
  double force = 0;   // N or N·m
};

// what the axis does now (SI, the rod's frame)
struct AxisActual {
  double position = 0;
  double velocity = 0;
};

// the emulation state of one axis between periods
struct AxisFollower {
  double last_setpoint = 0;     // counts: the csp setpoint of the previous period
  double last_speed = 0;        // |m/s| or |rad/s|: the csp interpolation speed then
  bool following = false;       // the previous period was Operation enabled
  bool stopping = false;        // a quick stop is under way
  double stop_target = 0;       // m or rad: where it comes to rest

  // the motion for the period of length `period` that begins now.
  // `table_accel` is the simulator's own acceleration limit of the axis
  // (table.json), which clips whatever is asked.
  AxisMotion next(const FakeCia402Drive& drive, const AxisConfig& axis, const AxisActual& actual, double period,
                  double table_accel);
};

// counts (double, unrounded) ↔ SI, by the axis's offset, direction and scale
double si_from_counts(const AxisConfig& axis, double counts);
double counts_from_si(const AxisConfig& axis, double si);

}  // namespace kicker
