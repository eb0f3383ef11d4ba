// Drives that stop without their master: the drive master runs in a process
// of its own (drive_master_process), boots the eight emulated drives of this
// process over UDP on loopback and moves the rods; then it is killed with
// SIGKILL (no clean-up, no last frame). Every drive must quick-stop by
// itself (its consumer heartbeat 0x1016 runs out, the abort-connection
// option 0x6007 = quick stop) within its heartbeat time after the master's
// last heartbeat, with a tolerance of one heartbeat check (one poll of the
// drives here, measured). With the emulated drives' SYNC watchdog on, the
// lost SYNC stops them sooner. Real time (SteadyClock); about 2 s each.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <string>
#include <thread>
#include <vector>

#include "drives_test_util.h"
#include "kicker/hardware/can/can_bridge.h"
#include "kicker/hardware/can/udp_transport.h"

extern char** environ;

namespace kicker {
namespace {

// a child process with its stdout on a non-blocking pipe
struct Child {
  pid_t pid = -1;
  int out = -1;
  std::string text;

  Child(const std::string& program, const std::string& arg) {
    int fds[2];
    if (::pipe(fds) != 0) return;
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&actions, fds[0]);
    std::string p = program, a = arg;
    char* argv[] = {p.data(), a.data(), nullptr};
    if (posix_spawn(&pid, p.c_str(), &actions, nullptr, argv, environ) != 0) pid = -1;
    posix_spawn_file_actions_destroy(&actions);
    ::close(fds[1]);
    out = fds[0];
    ::fcntl(out, F_SETFL, O_NONBLOCK);
  }
  ~Child() {
    if (pid > 0) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, nullptr, 0);
    }
    if (out >= 0) ::close(out);
  }
  // what the child printed so far
  const std::string& read() {
    char buf[256];
    for (ssize_t n; (n = ::read(out, buf, sizeof buf)) > 0;) text.append(buf, static_cast<std::size_t>(n));
    return text;
  }
};

// what each drive did after the kill
struct Stop {
  double killed = 0;                // s, the SIGKILL
  double max_gap = 0;               // s, the longest gap between two polls after it
  std::vector<double> stopped;      // s, when the drive left Operation enabled (−1: never)
  std::vector<double> last_heartbeat;  // s, the master's last heartbeat it saw
  std::vector<double> last_sync;       // s, the master's last SYNC it saw
  std::vector<cia402::State> state;    // the state it stopped in
  std::vector<double> end_velocity;    // counts/s, 0.5 s later
};

// boots the drives from a master process, lets the rods move, kills the
// master and watches the drives for three heartbeat times
Stop kill_master_while_moving(const DrivesConfig& cfg, bool sync_watchdog) {
  Stop out;
  SteadyClock clock;
  InProcessBus bus(clock);
  std::vector<std::unique_ptr<CanTransport>> ports;
  std::vector<std::unique_ptr<FakeCia402Drive>> drives;
  for (const AxisConfig& a : cfg.axes) {
    ports.push_back(bus.attach(a.name));
    drives.push_back(std::make_unique<FakeCia402Drive>(FakeCia402Drive::params_for(a, test::load_inertia(a)),
                                                       *ports.back()));
    if (!sync_watchdog) drives.back()->set_sync_watchdog(0);
  }
  auto gateway = bus.attach("gateway");
  UdpTransport link(UdpEndpoint{}, clock);
  CanBridge bridge(*gateway, link);

  Child master(KICKER_MASTER_PROCESS, std::to_string(link.local_port()));
  EXPECT_GT(master.pid, 0) << "cannot start " << KICKER_MASTER_PROCESS;
  if (master.pid <= 0) return out;
  // its port on the first line
  const double deadline = clock.now() + 10;
  while (master.read().find('\n') == std::string::npos && clock.now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  EXPECT_NE(master.text.find('\n'), std::string::npos) << "the master printed no port";
  if (master.text.find('\n') == std::string::npos) return out;
  link.set_peer_port(static_cast<std::uint16_t>(std::stoi(master.text)));

  // the emulated drives, polled as often as this loop runs; the longest gap
  // between two polls is the tolerance (one heartbeat check)
  double last_poll = clock.now();
  auto step = [&] {
    bridge.pump();
    for (auto& d : drives) d->poll();
    bridge.pump();
    const double now = clock.now();
    out.max_gap = std::max(out.max_gap, now - last_poll);
    last_poll = now;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  };
  while (master.read().find("moving") == std::string::npos && clock.now() < deadline) step();
  EXPECT_NE(master.text.find("moving"), std::string::npos) << "the master did not enable and move the drives";
  double fastest = 0;
  for (const auto& d : drives) {
    EXPECT_EQ(d->state(), cia402::State::OperationEnabled);
    fastest = std::max(fastest, std::abs(d->velocity()));
  }
  EXPECT_GT(fastest, 0) << "the rods were not moving";

  // the kill: no clean-up at all
  out.max_gap = 0;
  out.killed = clock.now();
  EXPECT_EQ(::kill(master.pid, SIGKILL), 0);
  int status = 0;
  EXPECT_EQ(::waitpid(master.pid, &status, 0), master.pid);
  master.pid = -1;
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);

  out.stopped.assign(drives.size(), -1);
  out.last_heartbeat.assign(drives.size(), 0);
  out.last_sync.assign(drives.size(), 0);
  out.state.assign(drives.size(), cia402::State::OperationEnabled);
  const double watch_until = out.killed + 3 * cfg.drive_consumer_timeout;
  while (clock.now() < watch_until) {
    step();
    for (std::size_t i = 0; i < drives.size(); ++i)
      if (out.stopped[i] < 0 && drives[i]->state() != cia402::State::OperationEnabled) {
        out.stopped[i] = clock.now();
        out.last_heartbeat[i] = drives[i]->last_master_heartbeat();
        out.last_sync[i] = drives[i]->last_sync();
        out.state[i] = drives[i]->state();
      }
  }
  // and they brake to a standstill
  for (int k = 0; k < 500; ++k) step();
  for (const auto& d : drives) out.end_velocity.push_back(d->velocity());
  return out;
}

// up to three runs: one where the drives were polled often enough to mean
// something (a poll gap under half the heartbeat time; on a loaded
// machine a gap can reach tens of ms)
Stop measured_run(const DrivesConfig& cfg, bool sync_watchdog) {
  Stop s;
  for (int attempt = 0; attempt < 3; ++attempt) {
    s = kill_master_while_moving(cfg, sync_watchdog);
    if (s.max_gap < 0.5 * cfg.drive_consumer_timeout) break;
    std::printf("poll gap %.1f ms: the machine is too busy for this run, again\n", 1000 * s.max_gap);
  }
  return s;
}

void print(const DrivesConfig& cfg, const Stop& s, std::size_t i) {
  std::printf("%-16s %-20s %6.1f ms after the kill, %6.1f ms after the last heartbeat (heartbeat time %.0f ms), "
              "%6.1f ms after the last SYNC; poll gap %.1f ms\n",
              cfg.axes[i].name.c_str(), cia402::state_name(s.state[i]), 1000 * (s.stopped[i] - s.killed),
              1000 * (s.stopped[i] - s.last_heartbeat[i]), 1000 * cfg.drive_consumer_timeout,
              1000 * (s.stopped[i] - s.last_sync[i]), 1000 * s.max_gap);
}

// the CiA 301/402 mechanism alone (a drive whose SYNC-loss reaction is not
// configured): the consumer heartbeat runs out, 0x6007 quick-stops
TEST(MasterKilled, EveryDriveQuickStopsWithinItsHeartbeatTimeAfterSigkill) {
  const DrivesConfig& cfg = test::shipped_drives();
  ASSERT_EQ(cfg.abort_connection_option, 3) << "the shipped config asks for a quick stop";
  const Stop s = measured_run(cfg, false);
  ASSERT_EQ(s.stopped.size(), cfg.axes.size());
  // (the poll gap is the tolerance)
  ASSERT_LT(s.max_gap, 0.5 * cfg.drive_consumer_timeout) << "the drives were polled too rarely";
  for (std::size_t i = 0; i < s.stopped.size(); ++i) {
    SCOPED_TRACE(cfg.axes[i].name);
    ASSERT_GT(s.stopped[i], 0) << "the drive did not stop";
    print(cfg, s, i);
    EXPECT_EQ(s.state[i], cia402::State::QuickStopActive);
    // within the heartbeat time of the master's last heartbeat, so of the kill
    EXPECT_LE(s.stopped[i] - s.last_heartbeat[i], cfg.drive_consumer_timeout + s.max_gap);
    EXPECT_LE(s.stopped[i] - s.killed, cfg.drive_consumer_timeout + s.max_gap);
    EXPECT_GT(s.stopped[i], s.killed);
    EXPECT_EQ(s.end_velocity[i], 0);
  }
}

// with the emulated drives' SYNC watchdog (as kicker drives-emulator and the
// virtual table run them): the lost SYNC stops them first, after 2.5 periods
TEST(MasterKilled, WithTheSyncWatchdogEveryDriveStopsEvenSooner) {
  const DrivesConfig& cfg = test::shipped_drives();
  const Stop s = measured_run(cfg, true);
  ASSERT_EQ(s.stopped.size(), cfg.axes.size());
  ASSERT_LT(s.max_gap, 0.5 * cfg.drive_consumer_timeout) << "the drives were polled too rarely";
  for (std::size_t i = 0; i < s.stopped.size(); ++i) {
    SCOPED_TRACE(cfg.axes[i].name);
    ASSERT_GT(s.stopped[i], 0) << "the drive did not stop";
    print(cfg, s, i);
    EXPECT_TRUE(s.state[i] == cia402::State::FaultReactionActive || s.state[i] == cia402::State::Fault)
        << cia402::state_name(s.state[i]);
    // 2.5 interpolation periods after the last SYNC, inside the heartbeat time
    EXPECT_LE(s.stopped[i] - s.last_sync[i], 2.5 * cfg.sync_period + s.max_gap);
    EXPECT_LE(s.stopped[i] - s.last_heartbeat[i], cfg.drive_consumer_timeout + s.max_gap);
    EXPECT_GT(s.stopped[i], s.killed);
    EXPECT_EQ(s.end_velocity[i], 0);
  }
}

}  // namespace
}  // namespace kicker
