// A test rig for the hardware runner: the Runner with its real drive master
// on an in-process CAN bus, eight FakeCia402Drives (their own motion), a
// ManualClock stepped in 1 ms ticks, and a camera double at the edge
// (FakeBallSensor: a ball fix per cycle, or none, or no frames at all).
#pragma once

#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <vector>

#include "kicker/hardware/can/in_process_bus.h"
#include "kicker/hardware/drives/fake_cia402_drive.h"
#include "kicker/hardware/runner/runner.h"

namespace kicker::test {

// the camera as the runner sees it, scripted by the test
class FakeBallSensor final : public BallSensor {
 public:
  explicit FakeBallSensor(const Clock& clock) : clock_(clock) {}
  void update() override {
    r_.new_frame = frames_on;
    if (!frames_on) return;
    r_.last_frame = clock_.now();
    ++r_.frames;
    if (ball_visible) {
      r_.ball = BallFix{ball, {0, 0}, 1.0, clock_.now()};
      r_.last_ball = clock_.now();
    } else {
      r_.ball.reset();
    }
  }
  const BallReading& reading() const override { return r_; }

  bool frames_on = true, ball_visible = true;
  Vec2 ball{0.0, 0.1};  // m, table frame

 private:
  const Clock& clock_;
  BallReading r_;
};

inline RunnerConfig shipped_runner_config() {
  static const RunnerConfig c = RunnerConfig::load(KICKER_SOURCE_DIR "/configs/hardware.json");
  return c;
}

struct RunnerRig {
  static constexpr double kTick = 0.001;

  explicit RunnerRig(RunnerConfig cfg = shipped_runner_config(), std::uint64_t seed = 1)
      : config(std::move(cfg)),
        bus(clock, FaultPlan{}, seed),
        model(DribbleForm::Combined),
        camera(clock),
        selector(seed) {
    master_port = bus.attach("master");
    for (const AxisConfig& a : config.drives.axes) {
      ports.push_back(bus.attach(a.name));
      const double inertia = a.kind == AxisKind::Slide ? 1.4 : 0.003;
      drives.push_back(std::make_unique<FakeCia402Drive>(FakeCia402Drive::params_for(a, inertia), *ports.back()));
    }
    master = std::make_unique<DriveMaster>(config.drives, *master_port);
    runner = std::make_unique<Runner>(config, model, *master, camera, clock, selector);
  }

  // the world between two cycles: 20 ticks of 1 ms, the drives polled each
  void between() {
    const int ticks = static_cast<int>(std::lround(config.period / kTick));
    for (int k = 0; k < ticks; ++k) {
      clock.advance(kTick);
      for (auto& d : drives) d->poll();
    }
  }
  // one runner cycle, then the world moves on by one period
  void step() {
    if (cycling) runner->cycle();
    between();
    ++cycles;
  }
  // boots and plays; fails the test when the drives do not come up
  void boot() {
    runner->start();
    for (int k = 0; k < config.boot_cycles && !runner->playing(); ++k) step();
    ASSERT_TRUE(runner->playing());
    // a few cycles of play: the supervisor sees frames and the ball
    for (int k = 0; k < 5; ++k) step();
    ASSERT_EQ(runner->supervisor().state(), SafetyState::Active);
  }
  // cycles until `done` holds after one (the number of cycles), or -1
  int cycles_until(const std::function<bool()>& done, int max_cycles) {
    for (int c = 1; c <= max_cycles; ++c) {
      step();
      if (done()) return c;
    }
    return -1;
  }
  // every drive's motor is stopped or braking: not following setpoints
  bool drives_stopped() const {
    for (const auto& d : drives) {
      const cia402::State s = d->state();
      if (s == cia402::State::OperationEnabled) return false;
    }
    return true;
  }

  RunnerConfig config;
  ManualClock clock{50.0};
  InProcessBus bus;
  MdpModel model;
  FakeBallSensor camera;
  RandomSelector selector;
  std::unique_ptr<CanTransport> master_port;
  std::vector<std::unique_ptr<CanTransport>> ports;
  std::vector<std::unique_ptr<FakeCia402Drive>> drives;
  std::unique_ptr<DriveMaster> master;
  std::unique_ptr<Runner> runner;
  bool cycling = true;  // false: the runner hangs (no cycles), the world goes on
  long cycles = 0;
};

}  // namespace kicker::test
