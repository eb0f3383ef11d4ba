// BallFilter: a constant-velocity Kalman filter over the camera's ball
// positions (SPEC §3). The camera is noisy (σ ≈ 3 mm), delayed (its frames
// carry the time they were taken) and sometimes drops a frame; the filter
// coasts through missing frames and re-initialises when the ball changes
// velocity abruptly (a kick, a bounce off a wall or a figure), detected by
// an innovation gate.
//
// State [x, y, vx, vy] at time(); all units SI. No MuJoCo: the same filter
// runs on the robot.
#pragma once

#include <optional>

#include <Eigen/Core>

#include "kicker/env/world/geometry.h"
#include "kicker/env/world/json_config.h"

namespace kicker {

struct BallFilterConfig {
  double measurement_sigma = 0.003;  // camera position noise (m)
  // white-acceleration process noise (m/s²). Small: between impacts the ball
  // rolls at almost constant velocity (rolling friction ≈ 0.1 m/s²); impacts
  // are caught by the gate. 0.1 keeps a still ball's speed estimate below
  // 0.03 m/s (the still class) under 3 mm noise; 2.0 would give σ ≈ 0.06 m/s.
  double accel_sigma = 0.1;
  double initial_speed_sigma = 1.0;  // velocity uncertainty at (re)initialisation (m/s)
  double gate_sigma = 4.0;           // innovation beyond this many σ is a surprise
  int surprises_to_reinit = 2;       // consecutive surprises → re-initialise
  double jump_distance = 0.05;       // a single innovation this large (m) → re-initialise at once
  double max_coast = 0.2;            // without a frame for longer (s) → estimate lost
  double min_crossing_speed = 1e-3;  // time_to_x: slower |vx| (m/s) never reaches a line

  // reads the members above from `node` (keys named as the members)
  static BallFilterConfig read(const JsonConfig::Node& node);
};

class BallFilter {
 public:
  explicit BallFilter(const BallFilterConfig& config = {});

  // forget everything
  void reset();
  // one camera frame: `time` is when it was taken; nullopt = ball not seen
  void update(double time, std::optional<Vec2> measurement);

  // an estimate exists and is not older than max_coast
  bool valid() const;
  double time() const { return time_; }   // s, time of the estimate
  Vec2 position() const;                  // m, at time()
  Vec2 velocity() const;                  // m/s
  double speed() const;                   // m/s
  double position_sigma() const;          // m, sqrt of the larger positional variance
  // constant-velocity prediction to time t (t may be before time())
  Vec2 predict(double t) const;
  // seconds after time() until the ball centre crosses x = c; nullopt when
  // the ball does not move towards c (or the estimate is not valid)
  std::optional<double> time_to_x(double c) const;

  int frames_missed() const { return missed_; }  // consecutive frames without a ball
  // the camera's last ball position (fused or not: a surprise is not fused)
  std::optional<Vec2> last_measurement() const { return last_measurement_; }
  double unseen_for() const { return time_ - last_seen_; }  // s since the last frame with a ball
  // the last update (re-)initialised the estimate from a measurement: the
  // first one, the first after a loss, a jump or repeated surprises
  bool reinitialized() const { return reinit_; }

 private:
  // at p with velocity 0 and the initial velocity variance
  void initialise(double time, Vec2 p);
  // at p1 with the velocity from p0 (taken at t0 < t1) to p1
  void initialise_from_two(double t0, Vec2 p0, double t1, Vec2 p1);
  void predict_to(double time);

  BallFilterConfig config_;
  Eigen::Vector4d x_ = Eigen::Vector4d::Zero();
  Eigen::Matrix4d P_ = Eigen::Matrix4d::Zero();
  double time_ = 0;
  double last_seen_ = 0;
  bool initialised_ = false;
  bool reinit_ = false;
  int missed_ = 0;
  int surprises_ = 0;
  bool fresh_ = false;  // initialised from one point; no measurement fused since
  std::optional<Vec2> last_measurement_;
  double last_measurement_time_ = 0;
};

}  // namespace kicker
