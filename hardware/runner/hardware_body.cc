#include "kicker/hardware/runner/hardware_body.h"

#include "kicker/hardware/drives/rod_axes.h"

namespace kicker {

HardwareBody::HardwareBody(DriveMaster& master, BallSensor& camera, const Clock& clock, double camera_latency,
                           double encoder_max_age)
    : master_(master),
      camera_(camera),
      clock_(clock),
      camera_latency_(camera_latency),
      encoder_max_age_(encoder_max_age) {}

Observation HardwareBody::read() {
  master_.read();
  camera_.update();
  const BallReading& r = camera_.reading();
  Observation obs;
  obs.time = clock_.now();
  if (r.new_frame && r.ball) {
    obs.ball = r.ball->table;
    obs.ball_time = *r.last_frame - camera_latency_;
  }
  obs.rods = rod_states_at(master_, obs.time, encoder_max_age_);
  return obs;
}

void HardwareBody::write(const RodCommands& commands) {
  const AxisSetpoints setpoints = axis_setpoints(commands);
  master_.write(setpoints);
}

}  // namespace kicker
