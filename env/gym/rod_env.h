// RodEnv: a Gymnasium-style environment at the 50 Hz control rate, the
// robot's four rods commanded directly (continuous actions). The opponent's
// rods are played by an OpponentPolicy (default: held still and centred).
//
//   kicker::RodEnv env(kicker::RodEnvConfig::load("configs/rod_env.json"));
//   auto [obs, info] = env.reset(42);
//   kicker::StepResult r = env.step(action);
//
// Action (16 = 4 rods × 4, rods in RodRole order goalkeeper, defender,
// midfield, attacker); out-of-range values are clipped, NaN is an error:
//   [4i+0] slide target, normalised to the rod's travel, [−1, 1]
//   [4i+1] angle target (rad) in [−π, π]; the rod turns to the equivalent
//          angle nearest its current one (0 = figures down, + = feet forward)
//   [4i+2] speed scale [0, 1] of the drive's speed limits (0 holds still)
//   [4i+3] torque scale [0, 1] of the drive's force/torque limits
// Observation, the robot's view (21 values):
//   [0] ball seen in the latest camera frame (1) or not (0)
//   [1..2] ball x, y (m): latest camera position (noisy, delayed), held while unseen
//   [3..4] ball vx, vy (m/s): difference of the last two camera positions
//   [5+4i ..] rod i: slide normalised to travel, angle wrapped to [−π, π),
//             slide velocity (m/s), angle velocity (rad/s), from the encoders
// Privileged (config "privileged": true) appends 22 values of truth:
//   [21..26] ball x, y, z, vx, vy, vz; [27+4i ..] opponent rod i in its own
//   frame, laid out as the robot's rods.
// Reward +1 when the robot scores, −1 when it concedes. terminated on a goal
// only; truncated on the time limit, a ball stalled out of every rod's reach
// (stall_seconds), or a ball out of play. Same seed, same episode.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "kicker/env/gym/spaces.h"
#include "kicker/env/sim/image.h"
#include "kicker/env/sim/sim_config.h"
#include "kicker/env/sim/sim_table.h"

namespace kicker {

struct RodEnvConfig {
  SimConfig sim;
  double episode_seconds = 60;  // time limit (s)
  double stall_seconds = 3;     // still ball out of every rod's reach (s)
  bool privileged = false;      // observation includes truth and opponent rods
  struct Serve {
    double x_lo, x_hi, y_lo, y_hi, speed_lo, speed_hi;  // m, m/s
  } serve{};
  struct Render {
    std::string camera;
    int width, height;
  } render{};

  static RodEnvConfig load(const std::filesystem::path& file);
};

enum class Truncation { None, TimeLimit, Stalled, OutOfPlay };
const char* truncation_name(Truncation t);

struct StepInfo {
  double sim_time = 0;            // s since reset
  GoalEvent goal = GoalEvent::None;
  BallState true_ball;            // world frame
  bool ball_seen = false;         // in the frame the robot read
  Truncation truncation = Truncation::None;
  std::int64_t cycle = 0;
};

struct ResetResult {
  std::vector<double> observation;
  StepInfo info;
};

struct StepResult {
  std::vector<double> observation;
  double reward = 0;
  bool terminated = false;
  bool truncated = false;
  StepInfo info;
};

// reset options: a given ball start instead of the random serve
struct ResetOptions {
  std::optional<Vec3> ball_position, ball_velocity;
};

class RodEnv {
 public:
  explicit RodEnv(const RodEnvConfig& config);
  ~RodEnv();
  RodEnv(RodEnv&&) noexcept;
  RodEnv& operator=(RodEnv&&) noexcept;

  // a seed restarts the random stream; without one the stream continues
  ResetResult reset(std::optional<std::uint64_t> seed = {}, const ResetOptions& options = {});
  StepResult step(const std::vector<double>& action);
  // the same step with the four rod commands given directly (the action
  // controllers of env/actions and scripted players use this)
  StepResult step(const RodCommands& commands);

  const Box& observation_space() const;
  const Box& action_space() const;
  Image render();  // RGB of the configured camera

  void set_opponent(std::shared_ptr<OpponentPolicy> policy);
  const RodEnvConfig& config() const;
  SimTable& sim();  // the underlying table (planners, tests)

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace kicker
