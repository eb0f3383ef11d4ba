// Helpers for the virtual table's tests: the shipped configuration (loaded
// once), and a rig of a VirtualTable with a DriveMaster on its bus, run as
// the runner will run it: every cycle master.cycle(setpoints), then
// table.advance().
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <memory>

#include "kicker/hardware/drives/drive_master.h"
#include "kicker/hardware/drives/rod_axes.h"
#include "kicker/hardware/virtual_table/virtual_table.h"

namespace kicker::test {

inline std::filesystem::path hardware_json() {
  return std::filesystem::path(KICKER_SOURCE_DIR) / "configs" / "hardware.json";
}

inline const VirtualTableConfig& shipped_virtual_table() {
  static const VirtualTableConfig c = VirtualTableConfig::load(hardware_json());
  return c;
}

struct TableRig {
  explicit TableRig(const VirtualTableConfig& config = shipped_virtual_table(), bool rendering = false)
      : bus(clock), table(config, bus, clock), master_port(bus.attach("master")),
        master(config.drives, *master_port) {
    table.set_rendering(rendering);
    for (int r = 0; r < kRodsPerTeam; ++r) commands[static_cast<std::size_t>(r)] = RodCommand{};
  }

  // one control cycle as the runner does it
  void cycle() {
    master.cycle(axis_setpoints(commands));
    table.advance();
    ++cycles;
  }
  void run(int n) {
    for (int i = 0; i < n; ++i) cycle();
  }
  bool run_until(const std::function<bool()>& done, int max_cycles) {
    for (int i = 0; i < max_cycles; ++i) {
      cycle();
      if (done()) return true;
    }
    return false;
  }
  bool all(AxisHealth h) const {
    for (int i = 0; i < kAxes; ++i)
      if (master.axis(i).health() != h) return false;
    return true;
  }
  void boot_and_enable() {
    master.start();
    ASSERT_TRUE(run_until([&] { return master.phase() == DriveMaster::Phase::Operational; }, 100))
        << DriveMaster::phase_name(master.phase()) << ": " << master.failure();
    master.set_enabled(true);
    ASSERT_TRUE(run_until([&] { return all(AxisHealth::Ok); }, 20));
  }

  ManualClock clock{100.0};
  InProcessBus bus;
  VirtualTable table;
  std::unique_ptr<CanTransport> master_port;
  DriveMaster master;
  RodCommands commands{};
  int cycles = 0;
};

}  // namespace kicker::test
