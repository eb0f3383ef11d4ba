// Soak: the hardware runner plays 60 simulated minutes through the virtual
// table (the pretrained table against Blocked, as the end-to-end test) and
// must hold: the process's resident memory grows by less than 2 MB after
// the first simulated minute; no cycle overruns the loop's budget (the
// 20 ms period) by its own work; and no safety stop.
//
// A cycle's own work is its thread's CPU time, so that a core taken by
// another process does not count. On a virtual machine without steal-time
// accounting that clock still runs while the host holds the virtual CPU,
// so a cycle over budget is replayed: the game is deterministic (one
// ManualClock, fixed seeds), and the same game is played again up to the
// last such cycle, whose CPU time is measured once more. A cycle over
// budget in both plays is the program's; one that is not is reported as
// the machine's. Each cycle's CPU time is split into the camera (ball
// location), the selector's choice and the rest.
//
// KICKER_SOAK_MINUTES shortens it (default 60). The virtual table renders
// every camera frame in software (OSMesa, most of the run's CPU time), so
// the run is slower than real time on this machine (docs/reliability.md).
#include <time.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <vector>

#include "runner_game.h"

namespace kicker {
namespace {

double resident_mb() {
  std::ifstream statm("/proc/self/statm");
  long size = 0, resident = 0;
  statm >> size >> resident;
  return static_cast<double>(resident) * static_cast<double>(::sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

double thread_cpu() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

// the loop thread's CPU time in the camera's part of the cycle
class TimedSensor final : public BallSensor {
 public:
  TimedSensor(BallSensor& inner, double& seconds) : inner_(inner), seconds_(seconds) {}
  void update() override {
    const double t0 = thread_cpu();
    inner_.update();
    seconds_ += thread_cpu() - t0;
  }
  const BallReading& reading() const override { return inner_.reading(); }

 private:
  BallSensor& inner_;
  double& seconds_;
};

// ... and in the selector's choice at a decision point
class TimedSelector final : public Selector {
 public:
  TimedSelector(Selector& inner, double& seconds) : inner_(inner), seconds_(seconds) {}
  MdpAction choose(MdpState state, const ActionMask& mask) override {
    const double t0 = thread_cpu();
    const MdpAction a = inner_.choose(state, mask);
    seconds_ += thread_cpu() - t0;
    return a;
  }
  void observe(const Transition& t) override { inner_.observe(t); }
  void perceive(const DecisionContext& c) override { inner_.perceive(c); }

 private:
  Selector& inner_;
  double& seconds_;
};

// CPU times in 0.1 ms bins up to 200 ms (fixed size: the soak's own
// bookkeeping must not grow the memory it watches)
class Histogram {
 public:
  void add(double seconds) {
    const auto bin = static_cast<std::size_t>(std::clamp(seconds / kBin, 0.0, static_cast<double>(kBins - 1)));
    ++counts_[bin];
    ++n_;
  }
  // the upper edge of the bin holding the q-quantile (ms)
  double quantile_ms(double q) const {
    const auto want = static_cast<long>(q * static_cast<double>(n_));
    long seen = 0;
    for (std::size_t i = 0; i < kBins; ++i)
      if ((seen += counts_[i]) > want) return 1e3 * kBin * static_cast<double>(i + 1);
    return 1e3 * kBin * kBins;
  }

 private:
  static constexpr double kBin = 1e-4;
  static constexpr std::size_t kBins = 2000;
  std::array<long, kBins> counts_{};
  long n_ = 0;
};

// one cycle over budget, and where its time went
struct Overrun {
  std::int64_t cycle = 0;  // the played cycle's number (RunnerStats::cycles)
  double played = 0, cpu = 0, camera = 0, choose = 0;
  bool decision = false;
};

// what one play of the soak measured
struct SoakPlay {
  RunnerStats runner;
  VirtualTableStats table;
  double rss_after_first_minute = -1, rss_end = 0;
  double max_cycle_cpu = 0, max_choose_cpu = 0;
  long over_budget = 0, hard_stops = 0;
  std::vector<Overrun> overruns;      // the first 20 cycles over budget
  std::vector<double> watched_cpu;    // the CPU time of each cycle asked for
  double cycle_p50 = 0, cycle_p99 = 0, cycle_p999 = 0, camera_p50 = 0, camera_p99 = 0, camera_p999 = 0;
  double wall = 0, advance_wall = 0;  // s: the whole play, the virtual table's advance()
  long log_lines = 0;
  std::uint64_t log_dropped = 0;
};

// plays `seconds` of the game; `watch`: cycle numbers (ascending) whose
// CPU time to report in watched_cpu
SoakPlay play(double seconds, const std::vector<std::int64_t>& watch = {}) {
  const std::string hw = KICKER_SOURCE_DIR "/configs/hardware.json";
  RunnerConfig config = RunnerConfig::load(hw);
  VirtualTableConfig vt = VirtualTableConfig::load(hw);
  config.camera_latency = vt.env.sim.camera.latency_cycles * config.period;
  TableData data = load_table(test::pretrained_table());
  MdpModel model(data.form);
  AdpAgent agent(model, data.config, data.rewards, 5);
  data.apply_to(agent);
  agent.iterate_offline();
  agent.set_learning(false);
  config.player = data.player;

  ManualClock clock;
  InProcessBus bus(clock);
  VirtualTable table(vt, bus, clock);
  table.reset(5);
  const Calibration cal = table.calibrate();
  std::unique_ptr<CanTransport> port = bus.attach("master");
  DriveMaster master(config.drives, *port);
  BallLocator locator(config.camera.detector, cal);
  PolledBallSensor polled(table.camera(), locator, clock);
  double camera_cpu = 0, choose_cpu = 0;  // in the current cycle
  TimedSensor sensor(polled, camera_cpu);
  TimedSelector selector(agent, choose_cpu);
  const auto log_file = std::filesystem::temp_directory_path() / ("kicker_soak_" + std::to_string(::getpid()) + ".jsonl");
  RunLog log(log_file, static_cast<std::size_t>(config.log_queue));
  Runner runner(config, model, master, sensor, clock, selector, &agent, &log);
  runner.start();

  SoakPlay p;
  p.overruns.reserve(20);
  p.watched_cpu.reserve(watch.size());
  std::size_t next_watch = 0;
  auto cycle_hist = std::make_unique<Histogram>(), camera_hist = std::make_unique<Histogram>();
  using WallClock = std::chrono::steady_clock;
  const WallClock::time_point wall_start = WallClock::now();
  double cpu_mark = thread_cpu();
  std::int64_t decisions = 0;
  std::atomic<bool> stop{false};
  runner.run(stop, seconds, [&] {
    // the cycle's own CPU time: from the end of the last advance() to now
    const double cycle_cpu = thread_cpu() - cpu_mark;
    if (runner.playing()) {
      const std::int64_t cycle = runner.stats().cycles;
      p.max_cycle_cpu = std::max(p.max_cycle_cpu, cycle_cpu);
      p.max_choose_cpu = std::max(p.max_choose_cpu, choose_cpu);
      cycle_hist->add(cycle_cpu);
      camera_hist->add(camera_cpu);
      if (cycle_cpu > config.period) {
        ++p.over_budget;
        if (p.overruns.size() < p.overruns.capacity())
          p.overruns.push_back({cycle, runner.stats().played_seconds, cycle_cpu, camera_cpu, choose_cpu,
                                runner.stats().decisions != decisions});
      }
      if (next_watch < watch.size() && watch[next_watch] == cycle) {
        p.watched_cpu.push_back(cycle_cpu);
        if (++next_watch == watch.size()) stop = true;
      }
      p.hard_stops += test::hard(runner.supervisor().state());
      if (p.rss_after_first_minute < 0 && runner.stats().played_seconds >= 60) {
        log.flush();
        p.rss_after_first_minute = resident_mb();
      }
    }
    decisions = runner.stats().decisions;
    camera_cpu = choose_cpu = 0;
    const WallClock::time_point a0 = WallClock::now();
    table.advance();
    p.advance_wall += std::chrono::duration<double>(WallClock::now() - a0).count();
    cpu_mark = thread_cpu();
  });
  p.wall = std::chrono::duration<double>(WallClock::now() - wall_start).count();
  log.flush();
  p.rss_end = resident_mb();
  std::filesystem::remove(log_file);
  p.runner = runner.stats();
  p.table = table.stats();
  p.log_lines = log.lines();
  p.log_dropped = log.dropped();
  p.cycle_p50 = cycle_hist->quantile_ms(0.5);
  p.cycle_p99 = cycle_hist->quantile_ms(0.99);
  p.cycle_p999 = cycle_hist->quantile_ms(0.999);
  p.camera_p50 = camera_hist->quantile_ms(0.5);
  p.camera_p99 = camera_hist->quantile_ms(0.99);
  p.camera_p999 = camera_hist->quantile_ms(0.999);
  return p;
}

TEST(RunnerSoak, AnHourThroughTheVirtualTableHoldsMemoryTimingAndSafety) {
  const char* env_minutes = std::getenv("KICKER_SOAK_MINUTES");
  const double minutes = env_minutes ? std::atof(env_minutes) : 60.0;
  ASSERT_GE(minutes, 2.0) << "KICKER_SOAK_MINUTES: at least 2 (the first minute is the baseline)";
  const double budget = RunnerConfig::load(KICKER_SOURCE_DIR "/configs/hardware.json").period;
  const SoakPlay p = play(minutes * 60);
  const RunnerStats& s = p.runner;
  std::printf("[ soak ] %.1f simulated minutes, %lld cycles, %lld decisions, goals %d:%d (referee); resident memory "
              "%.2f MB after the first minute, %.2f MB at the end (growth %.3f MB); cycle CPU time max %.2f ms "
              "(budget %.0f ms), %ld cycles over; choosing max %.2f ms; %ld cycles in a hard stop; %lld player "
              "errors; log lines %ld, dropped %llu\n",
              s.played_seconds / 60, static_cast<long long>(s.cycles), static_cast<long long>(s.decisions),
              p.table.goals_for, p.table.goals_against, p.rss_after_first_minute, p.rss_end,
              p.rss_end - p.rss_after_first_minute, 1e3 * p.max_cycle_cpu, 1e3 * budget, p.over_budget,
              1e3 * p.max_choose_cpu, p.hard_stops, static_cast<long long>(s.player_errors), p.log_lines,
              static_cast<unsigned long long>(p.log_dropped));
  std::printf("[ soak ] wall time %.1f s for %.1f simulated s (%.2f s per simulated s): %.1f s in the virtual "
              "table's advance(), %.1f s in the runner's cycles\n",
              p.wall, s.played_seconds, p.wall / std::max(s.played_seconds, 1e-9), p.advance_wall,
              p.wall - p.advance_wall);
  std::printf("[ soak ] cycle CPU time median %.1f ms, p99 %.1f ms, p99.9 %.1f ms; of it locating the ball: median "
              "%.1f ms, p99 %.1f ms, p99.9 %.1f ms\n",
              p.cycle_p50, p.cycle_p99, p.cycle_p999, p.camera_p50, p.camera_p99, p.camera_p999);

  // the cycles over budget, played again: the program's when they are over
  // again (more than the 20 listed: all the program's, no replay)
  long programs = p.over_budget;
  if (!p.overruns.empty() && p.over_budget == static_cast<long>(p.overruns.size())) {
    std::vector<std::int64_t> watch;
    for (const Overrun& o : p.overruns) watch.push_back(o.cycle);
    const SoakPlay again = play(p.overruns.back().played + 1.0, watch);
    programs = 0;
    for (std::size_t i = 0; i < p.overruns.size(); ++i) {
      const Overrun& o = p.overruns[i];
      const double replayed = i < again.watched_cpu.size() ? again.watched_cpu[i] : -1;
      const bool program = replayed < 0 || replayed > budget;
      programs += program;
      std::printf("[ soak ] cycle %lld (%.2f s of play) over budget: %.2f ms of CPU (%.2f ms locating the ball, "
                  "%.2f ms choosing%s); played again: %.2f ms: %s\n",
                  static_cast<long long>(o.cycle), o.played, 1e3 * o.cpu, 1e3 * o.camera, 1e3 * o.choose,
                  o.decision ? ", a decision" : "", 1e3 * replayed, program ? "the program's" : "the machine's");
    }
  }
  EXPECT_LT(p.rss_end - p.rss_after_first_minute, 2.0) << "MB of resident memory grown after the first minute";
  EXPECT_EQ(programs, 0) << "cycles whose own CPU time exceeded the period in both plays of the game";
  EXPECT_EQ(p.hard_stops, 0);
  EXPECT_EQ(p.log_dropped, 0u);
}

}  // namespace
}  // namespace kicker
