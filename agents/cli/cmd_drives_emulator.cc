// kicker drives-emulator: the robot's eight CiA 402 drives emulated in a
// process of their own (FakeCia402Drives on an in-process bus, bridged to
// the UDP framing of hardware/can/udp_framing.h), so that `kicker run
// --can udp` can boot, enable and command them from another process: a
// bring-up of the runner without the robot. The drives move their own
// motors within the configured limits; Ctrl-C stops.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <thread>
#include <vector>

#include "cli_args.h"
#include "commands.h"
#include "robot_args.h"
#include "kicker/env/world/paths.h"
#include "kicker/hardware/can/can_bridge.h"
#include "kicker/hardware/can/can_config.h"
#include "kicker/hardware/can/in_process_bus.h"
#include "kicker/hardware/can/udp_transport.h"
#include "kicker/hardware/drives/drive_config.h"
#include "kicker/hardware/drives/fake_cia402_drive.h"

namespace kicker::cli {

int cmd_drives_emulator(int argc, char** argv) {
  CliArgs args("drives-emulator",
               "Emulate the robot's eight CiA 402 drives over UDP on loopback (can.udp of the config: this\n"
               "process binds peer_port and sends to local_port), for `kicker run --can udp`.",
               {{"config", "FILE", "the hardware config (can.udp, drives)", "configs/hardware.json"},
                {"seconds", "T", "stop after T s (default: until Ctrl-C)", ""},
                {"slide-inertia", "KG", "the load of a slide axis (rod and figures)", "1.4"},
                {"turn-inertia", "KGM2", "the load of a turn axis (the figures' legs)", "0.003"}});
  if (!args.parse(argc, argv)) {
    std::cout << args.help();
    return 0;
  }
  const std::filesystem::path config_file = data_path(args.str("config"));
  const CanConfig can = CanConfig::load(config_file);
  const DrivesConfig drives = DrivesConfig::load(config_file);
  const double seconds = args.optional_str("seconds").empty() ? -1 : args.number("seconds");

  SteadyClock clock;
  InProcessBus bus(clock);
  std::vector<std::unique_ptr<CanTransport>> ports;
  std::vector<std::unique_ptr<FakeCia402Drive>> emulated;
  for (const AxisConfig& a : drives.axes) {
    ports.push_back(bus.attach("drive." + a.name));
    const double inertia = args.number(a.kind == AxisKind::Slide ? "slide-inertia" : "turn-inertia");
    emulated.push_back(std::make_unique<FakeCia402Drive>(FakeCia402Drive::params_for(a, inertia), *ports.back()));
  }
  std::unique_ptr<CanTransport> gateway = bus.attach("gateway");
  // the master's end is (local_port → peer_port); ours is the mirror image
  UdpEndpoint ours{can.udp.bind_address, can.udp.peer_port, can.udp.peer_address, can.udp.local_port};
  UdpTransport link(ours, clock);
  CanBridge bridge(*gateway, link);
  std::fprintf(stderr, "kicker drives-emulator: 8 drives on udp %s:%u, master expected at %s:%u; Ctrl-C stops\n",
               ours.bind_address.c_str(), ours.local_port, ours.peer_address.c_str(), ours.peer_port);

  StopOnSignal stop;
  const double start = clock.now();
  double next_report = start + 5.0;
  std::string reported;
  while (!stop.flag().load() && (seconds < 0 || clock.now() - start < seconds)) {
    bridge.pump();
    for (auto& d : emulated) d->poll();
    bridge.pump();
    // the drives' states whenever one changes, and every 5 s
    std::string states;
    for (std::size_t i = 0; i < emulated.size(); ++i)
      states += std::string(i ? ", " : "") + cia402::state_name(emulated[i]->state());
    if (states != reported || clock.now() >= next_report) {
      next_report = clock.now() + 5.0;
      reported = states;
      std::fprintf(stderr, "[%6.2f s] %llu frames forwarded; %s\n", clock.now() - start,
                   static_cast<unsigned long long>(bridge.forwarded()), states.c_str());
    }
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  return 0;
}

}  // namespace kicker::cli
