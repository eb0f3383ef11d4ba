// bench_can: what the CAN side of the robot costs per 20 ms cycle, and how
// much of the bus it uses.
//
//   BM_MasterCycle          DriveMaster::cycle() for 8 operational axes (feedback,
//                           csp interpolation, 8 RPDOs + SYNC), no drives listening
//   BM_MasterAndEightFakes  the same plus the eight FakeCia402Drives answering on
//                           the in-process bus (what a virtual table costs)
//
// The summary prints the master's cycle in µs and its fraction of the 20 ms
// cycle, and the bus load of one cycle (all frames, worst-case bit stuffing)
// as a fraction of 1 Mbit/s — all measured in this run.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "kicker/env/world/paths.h"
#include "kicker/hardware/can/in_process_bus.h"
#include "kicker/hardware/drives/drive_master.h"
#include "kicker/hardware/drives/fake_cia402_drive.h"

namespace {

using namespace kicker;

std::map<std::string, double> g_ns;  // benchmark name → ns per iteration

// a master and eight drives on one bus, booted and enabled
struct Table {
  DrivesConfig cfg = DrivesConfig::load(data_path("configs/hardware.json"));
  ManualClock clock{0.0};
  InProcessBus bus{clock};
  std::unique_ptr<CanTransport> master_port = bus.attach("master");
  std::vector<std::unique_ptr<CanTransport>> ports;
  std::vector<std::unique_ptr<FakeCia402Drive>> drives;
  std::unique_ptr<DriveMaster> master;
  std::array<AxisSetpoint, kAxes> sp{};
  int cycle = 0;

  Table() {
    for (const AxisConfig& a : cfg.axes) {
      ports.push_back(bus.attach(a.name));
      drives.push_back(std::make_unique<FakeCia402Drive>(
          FakeCia402Drive::params_for(a, a.kind == AxisKind::Slide ? 1.4 : 0.003), *ports.back()));
    }
    master = std::make_unique<DriveMaster>(cfg, *master_port);
    master->start();
    master->set_enabled(true);
    for (int k = 0; k < 1000; ++k) {  // 1 s in 1 ms ticks: boot and enable
      clock.advance(0.001);
      for (auto& d : drives) d->poll();
      if (k % 20 == 19) {
        master->cycle(sp);
      } else {
        master->poll();
      }
    }
    if (master->phase() != DriveMaster::Phase::Operational || master->axis(0).health() != AxisHealth::Ok) {
      std::fprintf(stderr, "bench_can: the table did not come up: %s\n", master->failure().c_str());
      std::exit(1);
    }
  }
  // moving setpoints: every axis on a slow sine, as in play
  void next_setpoints() {
    const double t = cycle++ * cfg.sync_period;
    for (int i = 0; i < kAxes; ++i) sp[static_cast<std::size_t>(i)].position = 0.05 * std::sin(3.0 * t + i);
  }
  void one_cycle(bool with_drives) {
    next_setpoints();
    if (with_drives) {
      for (int k = 0; k < 20; ++k) {
        clock.advance(0.001);
        for (auto& d : drives) d->poll();
      }
    } else {
      clock.advance(cfg.sync_period);
    }
    master->cycle(sp);
  }
};

void BM_MasterCycle(benchmark::State& state) {
  Table t;
  t.drives.clear();
  t.ports.clear();  // nobody listens: the frames go nowhere
  for (auto _ : state) t.one_cycle(false);
}
BENCHMARK(BM_MasterCycle)->Unit(benchmark::kMicrosecond);

void BM_MasterAndEightFakes(benchmark::State& state) {
  Table t;
  for (auto _ : state) t.one_cycle(true);
}
BENCHMARK(BM_MasterAndEightFakes)->Unit(benchmark::kMicrosecond);

// bits on the wire per cycle, counted by a listening port over 100 cycles
double bus_bits_per_cycle(int* frames) {
  Table t;
  auto logger = t.bus.attach("logger");
  for (CanEvent e = logger->receive(0); e.kind != CanEvent::Kind::None; e = logger->receive(0)) {
  }
  long bits = 0, n = 0;
  const int cycles = 100;
  for (int c = 0; c < cycles; ++c) {
    t.one_cycle(true);
    for (CanEvent e = logger->receive(0); e.kind != CanEvent::Kind::None; e = logger->receive(0)) {
      if (e.kind != CanEvent::Kind::Frame) continue;
      bits += frame_bits_worst_case(e.frame);
      ++n;
    }
  }
  *frames = static_cast<int>(std::lround(static_cast<double>(n) / cycles));
  return static_cast<double>(bits) / cycles;
}

class Recorder : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) g_ns[r.benchmark_name()] = r.GetAdjustedRealTime() * 1e3;  // µs → ns
    ConsoleReporter::ReportRuns(runs);
  }
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  Recorder rec;
  benchmark::RunSpecifiedBenchmarks(&rec);
  const double master_us = g_ns["BM_MasterCycle"] / 1e3, both_us = g_ns["BM_MasterAndEightFakes"] / 1e3;
  int frames = 0;
  const double bits = bus_bits_per_cycle(&frames);
  std::printf("\nsummary:\n");
  std::printf("  master cycle (8 axes)        %8.2f us  = %.4f %% of the 20 ms cycle\n", master_us, master_us / 200.0);
  std::printf("  master + 8 emulated drives   %8.2f us per cycle\n", both_us);
  std::printf("  bus per cycle                %d frames, %.0f bits worst case = %.1f %% of 1 Mbit/s\n", frames, bits,
              bits / 0.02 / 1e6 * 100.0);
  return 0;
}
