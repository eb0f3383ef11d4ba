// Helpers for the tests in tests/hardware/drives: the shipped drive
// configuration, and a rig of a DriveMaster and eight FakeCia402Drives on an
// in-process bus, stepped in 1 ms ticks on a ManualClock.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <functional>
#include <memory>
#include <vector>

#include "kicker/env/world/config_error.h"
#include "kicker/hardware/can/in_process_bus.h"
#include "kicker/hardware/drives/drive_config.h"
#include "kicker/hardware/drives/drive_master.h"
#include "kicker/hardware/drives/fake_cia402_drive.h"

namespace kicker::test {

inline std::filesystem::path hardware_config() {
  return std::filesystem::path(KICKER_SOURCE_DIR) / "configs" / "hardware.json";
}

inline const DrivesConfig& shipped_drives() {
  static const DrivesConfig c = DrivesConfig::load(hardware_config());
  return c;
}

// a slide carries the rod and its figures; a turn, the figures' legs
inline double load_inertia(const AxisConfig& a) { return a.kind == AxisKind::Slide ? 1.4 : 0.003; }

struct Rig {
  static constexpr double kTick = 0.001;

  explicit Rig(DrivesConfig cfg = shipped_drives(), FaultPlan plan = {}) : config(std::move(cfg)) {
    bus = std::make_unique<InProcessBus>(clock, std::move(plan));
    master_port = bus->attach("master");
    for (const AxisConfig& a : config.axes) {
      ports.push_back(bus->attach(a.name));
      drives.push_back(std::make_unique<FakeCia402Drive>(FakeCia402Drive::params_for(a, load_inertia(a)),
                                                         *ports.back()));
    }
    master = std::make_unique<DriveMaster>(config, *master_port);
    for (int i = 0; i < kAxes; ++i) setpoints[static_cast<std::size_t>(i)].position = 0;
  }

  // one millisecond: the drives and the master handle their frames; a
  // control cycle runs when the clock crosses a multiple of sync_period
  void tick() {
    clock.advance(kTick);
    for (auto& d : drives) d->poll();
    ++ticks;
    if (ticks % cycle_ticks() == 0) {
      master->cycle(setpoints);
      ++cycles;
    } else {
      master->poll();
    }
  }
  int cycle_ticks() const { return static_cast<int>(std::lround(config.sync_period / kTick)); }
  void run_cycles(int n) {
    for (int k = 0; k < n * cycle_ticks(); ++k) tick();
  }
  // runs until `done` holds after a cycle (true) or `max_cycles` pass (false)
  bool run_until(const std::function<bool()>& done, int max_cycles) {
    for (int c = 0; c < max_cycles; ++c) {
      run_cycles(1);
      if (done()) return true;
    }
    return false;
  }
  bool all(AxisHealth h) const {
    for (int i = 0; i < kAxes; ++i)
      if (master->axis(i).health() != h) return false;
    return true;
  }
  // boots and enables every axis; fails the test if that takes too long
  void boot_and_enable() {
    master->start();
    ASSERT_TRUE(run_until([&] { return master->phase() == DriveMaster::Phase::Operational; }, 50))
        << DriveMaster::phase_name(master->phase()) << ": " << master->failure();
    master->set_enabled(true);
    ASSERT_TRUE(run_until([&] { return all(AxisHealth::Ok); }, 10));
  }
  FakeCia402Drive& drive(RodRole r, AxisKind k) { return *drives[static_cast<std::size_t>(axis_index(r, k))]; }
  AxisSetpoint& setpoint(RodRole r, AxisKind k) { return setpoints[static_cast<std::size_t>(axis_index(r, k))]; }
  const Axis& axis(RodRole r, AxisKind k) const { return master->axis(r, k); }

  DrivesConfig config;
  ManualClock clock{100.0};
  std::unique_ptr<InProcessBus> bus;
  std::unique_ptr<CanTransport> master_port;
  std::vector<std::unique_ptr<CanTransport>> ports;
  std::vector<std::unique_ptr<FakeCia402Drive>> drives;
  std::unique_ptr<DriveMaster> master;
  std::array<AxisSetpoint, kAxes> setpoints{};
  long ticks = 0;
  long cycles = 0;
};

}  // namespace kicker::test
