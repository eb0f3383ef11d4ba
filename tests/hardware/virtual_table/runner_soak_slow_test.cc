// Soak: the hardware runner plays 60 simulated minutes through the virtual
// table (the pretrained table against Blocked, as the end-to-end test) and
// must hold: the process's resident memory grows by less than 2 MB after
// the first simulated minute; no cycle overruns the loop's budget (the
// 20 ms period) by its own work — the cycle's thread CPU time, so that a
// core taken by another process on this shared machine does not count;
// and no safety stop. KICKER_SOAK_MINUTES shortens it (default 60); at
// about 0.8 s per simulated second here, 60 minutes take about 50 minutes.
#include <time.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>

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

TEST(RunnerSoak, AnHourThroughTheVirtualTableHoldsMemoryTimingAndSafety) {
  const char* env_minutes = std::getenv("KICKER_SOAK_MINUTES");
  const double minutes = env_minutes ? std::atof(env_minutes) : 60.0;
  ASSERT_GE(minutes, 2.0) << "KICKER_SOAK_MINUTES: at least 2 (the first minute is the baseline)";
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
  PolledBallSensor sensor(table.camera(), locator, clock);
  const auto log_file = std::filesystem::temp_directory_path() / ("kicker_soak_" + std::to_string(::getpid()) + ".jsonl");
  RunLog log(log_file, static_cast<std::size_t>(config.log_queue));
  Runner runner(config, model, master, sensor, clock, agent, &agent, &log);
  runner.start();

  double rss_after_first_minute = -1, max_cycle_cpu = 0, cpu_mark = thread_cpu();
  long over_budget = 0, hard_stops = 0;
  std::atomic<bool> stop{false};
  runner.run(stop, minutes * 60, [&] {
    // the cycle's own CPU time: from the end of the last advance() to now
    const double cycle_cpu = thread_cpu() - cpu_mark;
    if (runner.playing()) {
      max_cycle_cpu = std::max(max_cycle_cpu, cycle_cpu);
      over_budget += cycle_cpu > config.period;
      hard_stops += test::hard(runner.supervisor().state());
      if (rss_after_first_minute < 0 && runner.stats().played_seconds >= 60) {
        log.flush();
        rss_after_first_minute = resident_mb();
      }
    }
    table.advance();
    cpu_mark = thread_cpu();
  });
  log.flush();
  const double rss_end = resident_mb();
  std::filesystem::remove(log_file);
  const RunnerStats& s = runner.stats();
  std::printf("[ soak ] %.1f simulated minutes, %lld cycles, %lld decisions, goals %d:%d (referee); resident memory "
              "%.2f MB after the first minute, %.2f MB at the end (growth %.3f MB); cycle CPU time max %.2f ms "
              "(budget %.0f ms), %ld cycles over; %ld cycles in a hard stop; %lld player errors; log lines %ld, "
              "dropped %llu\n",
              s.played_seconds / 60, static_cast<long long>(s.cycles), static_cast<long long>(s.decisions),
              table.stats().goals_for, table.stats().goals_against, rss_after_first_minute, rss_end,
              rss_end - rss_after_first_minute, 1e3 * max_cycle_cpu, 1e3 * config.period, over_budget, hard_stops,
              static_cast<long long>(s.player_errors), log.lines(), static_cast<unsigned long long>(log.dropped()));
  EXPECT_LT(rss_end - rss_after_first_minute, 2.0) << "MB of resident memory grown after the first minute";
  EXPECT_EQ(over_budget, 0) << "cycles whose own CPU time exceeded the period";
  EXPECT_EQ(hard_stops, 0);
  EXPECT_EQ(log.dropped(), 0u);
}

}  // namespace
}  // namespace kicker
