// OpponentProfile: the parameters of one scripted opponent of SPEC §7
// (configs/opponents/<name>.json): the human's perception (reaction delay,
// position error), its shots and passes, its habits, and for the Dynamic
// model its memory of the robot's habits and the distribution from which a
// new player's skills are drawn (thesis §5.2: "a stranger with very
// different skills comes"). SI units; kick speeds are the rotary speed of
// the swing (rad/s) and its torque limit (N m), as in configs/actions.json.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>

#include "kicker/env/world/json_config.h"

namespace kicker {

// which way a player's shots go: always one direction, or a fresh choice
// per shot (alternating left/right, or uniformly random)
enum class ShotHabit { Forward, Left, Right, Alternate, Random };
const char* shot_habit_name(ShotHabit h);

// the skills of one player: what Dynamic redraws for every new player
struct OpponentSkills {
  int reaction_delay_cycles = 5;  // observations reach the decision this many 20 ms cycles late
  double position_error = 0.004;  // σ of the Gaussian error of the perceived ball position (m)
  double error_time = 0.2;        // its correlation time (s): a misjudgement drifts, it does not flicker
  double shot_speed = 100;        // swing speed of a shot (rad/s)
  double accuracy = 0.9;          // probability a shot goes in the intended direction
};

// a closed interval [lo, hi] to draw from
struct Range {
  double lo = 0, hi = 0;
};

struct OpponentProfile {
  std::filesystem::path file;  // where it was loaded from (error messages); empty if built in code
  OpponentSkills skills;       // the nominal player
  struct Shot {
    double torque = 3.0;                 // torque limit of a shot's swing (N m)
    ShotHabit habit = ShotHabit::Forward;
  } shot;
  // the friendly pass of Centered and the non-aggressive pass of Blocked
  struct Pass {
    double speed = 8.0;    // swing speed (rad/s)
    double torque = 0.6;   // torque limit (N m)
  } pass;
  double aggressiveness = 0.8;  // probability of shooting (rather than passing) a controlled ball
  double hold_time = 0.3;       // a locked ball is held this long before the shot or pass (s)
  double clear_time = 1.0;      // after a pass, the rods in front stay turned up at most this long (s)
  // Dynamic: what it remembers of the robot's shots, per robot state
  struct Memory {
    int repeats = 4;              // the same habit this many times in a row → anticipated
    double lateral_threshold = 0.03;  // |lateral shift at the goalkeeper line| below this: forward (m)
    double track_distance = 0.03; // a shot's direction is measured once the ball moved this far (m)
  };
  std::optional<Memory> memory;
  // Dynamic: a new player's skills are drawn uniformly from these ranges
  struct SkillRanges {
    std::array<int, 2> reaction_delay_cycles{3, 12};
    Range position_error{0.002, 0.01};
    Range shot_speed{40, 100};
    Range accuracy{0.6, 1.0};
  };
  std::optional<SkillRanges> skill_ranges;

  // loads and validates every key; ConfigError names the file and the key
  static OpponentProfile load(const std::filesystem::path& file);
  static OpponentProfile read(const JsonConfig::Node& node);
};

inline constexpr int kMaxReactionDelayCycles = 50;  // 1 s

// a player's skills drawn from the ranges (deterministic in `seed`); the
// error's correlation time is not drawn
OpponentSkills draw_skills(const OpponentProfile::SkillRanges& ranges, std::uint64_t seed,
                           double error_time = 0.2);

}  // namespace kicker
