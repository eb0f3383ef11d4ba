// drive_master_process: a DriveMaster in a process of its own, for the test
// that kills it (master_killed_test.cc). It talks CAN over UDP on loopback
// to the test's emulated drives, boots and enables them with the shipped
// configs/hardware.json, and moves every axis on a sine. It prints its UDP
// port on the first line, "moving" once every axis follows, and runs until
// it is killed. Usage: drive_master_process PEER_PORT
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <span>
#include <thread>

#include "kicker/hardware/can/clock.h"
#include "kicker/hardware/can/udp_transport.h"
#include "kicker/hardware/drives/drive_config.h"
#include "kicker/hardware/drives/drive_master.h"

int main(int argc, char** argv) {
  using namespace kicker;
  if (argc != 2) {
    std::fprintf(stderr, "usage: drive_master_process PEER_PORT\n");
    return 2;
  }
  const DrivesConfig cfg = DrivesConfig::load(std::filesystem::path(KICKER_SOURCE_DIR) / "configs" / "hardware.json");
  SteadyClock clock;
  UdpTransport link(UdpEndpoint{"127.0.0.1", 0, "127.0.0.1", static_cast<std::uint16_t>(std::atoi(argv[1]))}, clock);
  std::printf("%u\n", link.local_port());
  std::fflush(stdout);

  DriveMaster master(cfg, link);
  std::array<AxisSetpoint, kAxes> setpoints{};
  master.start();
  double next_cycle = clock.now(), moving_since = -1;
  bool said = false;
  for (;;) {
    const double now = clock.now();
    if (now >= next_cycle) {
      // slides ±3 cm, turns ±0.5 rad, at 1 Hz
      for (int i = 0; i < kAxes; ++i)
        setpoints[static_cast<std::size_t>(i)].position = (i % 2 == 0 ? 0.03 : 0.5) * std::sin(2 * M_PI * now + i);
      master.cycle(setpoints);
      next_cycle += cfg.sync_period;
      if (master.phase() == DriveMaster::Phase::Operational) master.set_enabled(true);
      if (master.phase() == DriveMaster::Phase::Failed) {
        std::fprintf(stderr, "drive_master_process: %s\n", master.failure().c_str());
        return 1;
      }
      bool all_ok = true;
      for (int i = 0; i < kAxes; ++i) all_ok = all_ok && master.axis(i).health() == AxisHealth::Ok;
      if (all_ok && moving_since < 0) moving_since = now;
      if (!said && moving_since >= 0 && now - moving_since > 0.3) {
        std::printf("moving\n");
        std::fflush(stdout);
        said = true;
      }
    } else {
      master.poll();
    }
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
}
