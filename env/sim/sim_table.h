// SimTable: the MuJoCo table as a Body. The robot writes its four rod
// commands; write() lets the opponent policy command its rods, then advances
// the physics by one control period (20 ms in substeps), with the drive model
// on every axis. read() gives the robot's sensing: the camera's ball position
// (noise, latency, dropped frames) and its own encoders.
//
// Constant model vs changing data, as in MuJoCo: the model is loaded once;
// everything that changes (MuJoCo state, drive references, sensor buffers,
// random generator) is saved and restored as a whole by save()/restore().
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "kicker/env/sim/ball_world.h"
#include "kicker/env/sim/contact_pair.h"
#include "kicker/env/sim/free_axes.h"
#include "kicker/env/sim/motor_model.h"
#include "kicker/env/sim/sim_config.h"
#include "kicker/env/sim/step_schedule.h"
#include "kicker/env/world/body.h"
#include "kicker/env/world/opponent_policy.h"

struct mjModel_;
struct mjData_;

namespace kicker {

struct Vec3 {
  double x = 0, y = 0, z = 0;
};

// the true ball, in the world frame
struct BallState {
  Vec3 position, velocity, angular_velocity;
};

enum class GoalEvent { None, RobotScored, OpponentScored };
const char* goal_event_name(GoalEvent g);

// a camera frame as the robot will read it
struct CameraFrame {
  double time = 0;
  std::optional<Vec2> ball;
};

// everything about the simulation that changes; restore() makes the
// simulation continue bit for bit as it did after save()
struct SimState {
  // the whole mjData: every field MuJoCo carries between steps, warm starts
  // included (a snapshot, shared between copies of this state)
  std::shared_ptr<const mjData_> mj;
  struct Axis {
    TrapezoidProfile slide, hinge;
  };
  std::array<Axis, 2 * kRodsPerTeam> axes{};
  std::array<RodCommand, 2 * kRodsPerTeam> commands{};
  std::deque<CameraFrame> frames;
  std::mt19937_64 rng;
  GoalEvent goal = GoalEvent::None;
  std::int64_t cycle = 0;
  bool free = false;  // the last step was a free step (mj's body poses are older)
};

class SimTable final : public Body {
 public:
  explicit SimTable(const SimConfig& config);
  ~SimTable() override;
  SimTable(const SimTable&) = delete;
  SimTable& operator=(const SimTable&) = delete;

  // the start of an episode: rods centred and vertical, ball at rest at the
  // centre, sensor buffers cleared, randomness from `seed`
  void reset(std::uint64_t seed);
  // put the ball somewhere (world frame); clears a goal event
  void place_ball(const Vec3& position, const Vec3& velocity = {}, const Vec3& angular_velocity = {});
  // put a rod at a slide and angle at rest (its drive holds it there)
  void place_rod(Team team, RodRole role, double slide, double angle);

  // Body: the robot's view, the robot's commands (advances one cycle)
  Observation read() override;
  void write(const RodCommands& commands) override;
  double time() const override;

  // the opponent's rods are played by this policy (default: HoldCentered)
  void set_opponent(std::shared_ptr<OpponentPolicy> policy);
  // what the opponent sees, in its own frame: true ball, both teams' rods
  Observation opponent_view() const;
  // the opponent's last commands (what its policy is given before it acts)
  RodCommands opponent_commands() const {
    RodCommands c{};
    for (int i = 0; i < kRodsPerTeam; ++i) c[i] = s_.commands[kRodsPerTeam + i];
    return c;
  }

  // ground truth
  BallState ball() const;
  RodStates rods(Team team) const;  // in the team's own frame
  GoalEvent goal() const { return s_.goal; }
  bool ball_out_of_play() const;
  std::int64_t cycle() const { return s_.cycle; }

  SimState save() const;
  void restore(const SimState& state);

  // step with MuJoCo's own mj_step, posing every geom, site, camera and
  // light each step: the reference the shortened position stage is tested
  // and benchmarked against (default off; the physics is the same bit for bit)
  void use_mj_step(bool on) { use_mj_step_ = on; }

  // one coarse physics step with the current commands (benchmarks)
  void substep();
  // slots per control cycle (each the model's coarse timestep; StepSchedule
  // splits a slot where a contact can happen)
  int substeps_per_cycle() const { return substeps_; }
  // what the schedule did since construction (not part of the state)
  struct StepCounts {
    std::int64_t slots = 0, refined_slots = 0, steps = 0;
    std::int64_t free_steps = 0;  // of the steps: free steps (ball and rods apart)
    std::int64_t partial_steps = 0;  // of the steps: partial steps (some rods apart)
    std::int64_t rest_steps = 0;     // of the free steps: the ball still, not stepped
  };
  const StepCounts& step_counts() const { return step_counts_; }

  const SimConfig& config() const { return config_; }
  const TableConfig& table() const { return config_.table; }
  const mjModel_* model() const { return m_; }
  // the whole mjData, as mj_step would leave it: the poses of geoms, sites,
  // cameras and lights that the last steps did not need are completed first
  // (after a free step, the bodies' too, at the current state)
  mjData_* data();

 private:
  struct AxisIds {
    int slide_qpos, slide_dof, hinge_qpos, hinge_dof, slide_act, hinge_act;
  };
  int axis_index(Team team, RodRole role) const {
    return static_cast<int>(team) * kRodsPerTeam + static_cast<int>(role);
  }
  void step(double dt);  // drives, then one mj_step of dt
  // drives, then the ball in ball_world_ and the rods by free_axes_: a step
  // in which no figure can reach the ball (physics.free_steps)
  void free_step(double dt, std::uint32_t limited = 0);
  // the ball is still: every component of its velocity and of its last
  // acceleration below physics.rest_speed and rest_acceleration
  bool ball_at_rest() const;
  // drives, then the ball and the rods of `rods` (bit k: axis k's rod) in
  // their ball world and every other rod by free_axes_: a step in which no
  // figure of another rod can reach the ball (physics.partial_steps)
  void partial_step(std::uint32_t rods, double dt, std::uint32_t limited = 0);
  // the rods of `limited` (at a travel limit, out of the ball's reach) each
  // in its rod world (physics.limit_worlds), and every other axis that
  // `rods` leaves out by FreeAxes
  void step_apart(std::uint32_t rods, std::uint32_t limited, double dt);
  // the ball or rod world in `slot`, built when first needed (BallWorld's
  // `rods` and `with_ball`)
  BallWorld& world(std::unique_ptr<BallWorld>& slot, std::uint32_t rods, bool with_ball);
  // the rods with an axis at a travel limit (bit k: axis k's rod)
  std::uint32_t rods_at_limits() const;
  // of `rods`, those with a figure within physics.contact_slack of the ball
  // now (bit k: axis k's rod): MuJoCo makes a step's contacts at its start,
  // so a rod none of whose figures touches the ball then does not interact
  // with it in the step (physics.contact_steps)
  std::uint32_t touching_rods(std::uint32_t rods) const;
  void drive(double dt);  // the motor model and servo commands of one step
  // mj_step with a position stage that poses only the geoms the ball's
  // contact pairs in use test (live_geoms_); every other result is
  // mj_step's, bit for bit
  void mj_step_live();
  // the poses mj_step_live skipped: every geom and site, cameras and lights
  void complete_poses();
  // one geom's or site's world pose from its body's (mj_kinematics's)
  void pose_geom(int geom);
  void pose_site(int site);
  // the ball's contact pairs MuJoCo tests: the table's own (field, walls,
  // goals) and those of the rods in `rods` (bit k: axis k's rod)
  void use_pairs(std::uint32_t rods);
  void index_pairs(const std::string& file);
  std::array<AxisKinematics, 2 * kRodsPerTeam> axis_kinematics() const;
  void capture_frame();
  void check_goal();
  RodState rod_state(int axis) const;

  SimConfig config_;
  mjModel_* m_ = nullptr;
  mjData_* d_ = nullptr;
  struct DataPool;                   // saved states' mjData, recycled (sim_table.cc)
  std::shared_ptr<DataPool> saved_;
  int substeps_ = 0;
  int ball_qpos_ = 0, ball_dof_ = 0;
  int goal_site_[2] = {0, 0};  // [0] robot's own goal, [1] opponent's goal
  std::array<AxisIds, 2 * kRodsPerTeam> ids_{};
  std::array<double, 2 * kRodsPerTeam> slide_kp_{}, slide_kv_{}, hinge_kp_{}, hinge_kv_{};
  std::shared_ptr<OpponentPolicy> opponent_;
  StepSchedule schedule_;
  std::unique_ptr<BallWorld> ball_world_;  // free steps (null: off)
  std::unique_ptr<FreeAxes> free_axes_;
  // partial steps' ball worlds by their rods, built when first needed
  std::map<std::uint32_t, std::unique_ptr<BallWorld>> partial_worlds_;
  // each rod alone, for a rod at a travel limit (built when first needed)
  std::array<std::unique_ptr<BallWorld>, 2 * kRodsPerTeam> rod_worlds_;
  // every contact pair as the model has them, the table's own first, then
  // by rod; m_'s pair arrays hold the ones in use (rods_in_use_)
  std::vector<ContactPair> static_pairs_;
  std::array<std::vector<ContactPair>, 2 * kRodsPerTeam> rod_pairs_{};
  std::uint32_t rods_in_use_ = 0;
  static constexpr std::uint32_t kNoRodsWritten = ~StepSchedule::kAllRods;  // no pair written yet
  // the moving geoms the pairs in use test (the world's never move: their
  // poses stay as the last full position stage left them): the table's
  // own pairs' (the ball) and each rod's
  std::vector<int> live_geoms_, static_live_geoms_;
  std::array<std::vector<int>, 2 * kRodsPerTeam> rod_live_geoms_{};
  bool poses_complete_ = true;
  bool use_mj_step_ = false;
  StepCounts step_counts_;
  SimState s_;  // the changing part outside MuJoCo (s_.mj unused here)
};

}  // namespace kicker
