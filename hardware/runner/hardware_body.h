// HardwareBody: the real table as a Body (env/world/body.h), the same
// interface the simulator implements. read() gives the camera's newest ball
// fix and the eight drives' encoder feedback as an Observation; write()
// turns the four RodCommands into the drives' setpoints and limits for this
// cycle (one SYNC). It keeps no period of its own: the runner's loop does.
#pragma once

#include "kicker/env/world/body.h"
#include "kicker/hardware/can/clock.h"
#include "kicker/hardware/drives/drive_master.h"
#include "kicker/hardware/runner/ball_sensor.h"

namespace kicker {

class HardwareBody final : public Body {
 public:
  // camera_latency: s from a frame's exposure to its arrival (ball_time);
  // encoder_max_age: the drives' feedback is extrapolated to now by at most
  // this (s; 0 = as reported)
  HardwareBody(DriveMaster& master, BallSensor& camera, const Clock& clock, double camera_latency = 0,
               double encoder_max_age = 0);

  // the ball only in a cycle in which a new frame showed it (the world
  // model's filter predicts in between); the rods from the drives' TPDOs
  Observation read() override;
  // the commands as the drives' setpoints and this cycle's SYNC (ignored
  // until the drives are operational); read() and write() alternate
  void write(const RodCommands& commands) override;
  double time() const override { return clock_.now(); }

  const BallReading& camera() const { return camera_.reading(); }
  DriveMaster& master() { return master_; }

 private:
  DriveMaster& master_;
  BallSensor& camera_;
  const Clock& clock_;
  double camera_latency_;
  double encoder_max_age_;
};

}  // namespace kicker
