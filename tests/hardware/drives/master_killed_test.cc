// Drives that stop without their master: the drive master runs in a process
// of its own (drive_master_process), boots the eight emulated drives of this
// process over UDP on loopback and moves the rods; then it is killed with
// SIGKILL (no clean-up, no last frame). Every drive must quick-stop by
// itself (its consumer heartbeat 0x1016 runs out, the abort-connection
// option 0x6007 = quick stop) within its heartbeat time after the master's
// last heartbeat, with a tolerance of one heartbeat check (one poll of the
// drives here, measured). Real time (SteadyClock); about 2 s.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <thread>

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

TEST(MasterKilled, EveryDriveQuickStopsWithinItsHeartbeatTimeAfterSigkill) {
  const DrivesConfig& cfg = test::shipped_drives();
  ASSERT_EQ(cfg.abort_connection_option, 3) << "the shipped config asks for a quick stop";
  SteadyClock clock;
  InProcessBus bus(clock);
  std::vector<std::unique_ptr<CanTransport>> ports;
  std::vector<std::unique_ptr<FakeCia402Drive>> drives;
  for (const AxisConfig& a : cfg.axes) {
    ports.push_back(bus.attach(a.name));
    drives.push_back(std::make_unique<FakeCia402Drive>(FakeCia402Drive::params_for(a, test::load_inertia(a)),
                                                       *ports.back()));
  }
  auto gateway = bus.attach("gateway");
  UdpTransport link(UdpEndpoint{}, clock);
  CanBridge bridge(*gateway, link);

  Child master(KICKER_MASTER_PROCESS, std::to_string(link.local_port()));
  ASSERT_GT(master.pid, 0) << "cannot start " << KICKER_MASTER_PROCESS;
  // its port on the first line
  const double deadline = clock.now() + 10;
  while (master.read().find('\n') == std::string::npos && clock.now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ASSERT_NE(master.text.find('\n'), std::string::npos) << "the master printed no port";
  link.set_peer_port(static_cast<std::uint16_t>(std::stoi(master.text)));

  // the emulated drives, polled as often as this loop runs; the longest gap
  // between two polls is the tolerance (one heartbeat check)
  double last_poll = clock.now(), max_gap = 0;
  auto step = [&] {
    bridge.pump();
    for (auto& d : drives) d->poll();
    bridge.pump();
    const double now = clock.now();
    max_gap = std::max(max_gap, now - last_poll);
    last_poll = now;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  };
  while (master.read().find("moving") == std::string::npos && clock.now() < deadline) step();
  ASSERT_NE(master.text.find("moving"), std::string::npos) << "the master did not enable and move the drives";
  double fastest = 0;
  for (const auto& d : drives) {
    EXPECT_EQ(d->state(), cia402::State::OperationEnabled);
    fastest = std::max(fastest, std::abs(d->velocity()));
  }
  EXPECT_GT(fastest, 0) << "the rods were not moving";

  // the kill: no clean-up at all
  max_gap = 0;
  const double killed = clock.now();
  ASSERT_EQ(::kill(master.pid, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(master.pid, &status, 0), master.pid);
  master.pid = -1;
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);

  std::vector<double> stopped(drives.size(), -1), last_heartbeat(drives.size(), 0);
  const double watch_until = killed + 3 * cfg.drive_consumer_timeout;
  while (clock.now() < watch_until) {
    step();
    for (std::size_t i = 0; i < drives.size(); ++i)
      if (stopped[i] < 0 && drives[i]->state() == cia402::State::QuickStopActive) {
        stopped[i] = clock.now();
        last_heartbeat[i] = drives[i]->last_master_heartbeat();
      }
  }
  ASSERT_LT(max_gap, 0.02) << "the drives were polled too rarely for the measurement to mean anything";
  for (std::size_t i = 0; i < drives.size(); ++i) {
    SCOPED_TRACE(cfg.axes[i].name);
    ASSERT_GT(stopped[i], 0) << "no quick stop; state " << cia402::state_name(drives[i]->state());
    // within the heartbeat time of the master's last heartbeat, and so of the kill
    EXPECT_LE(stopped[i] - last_heartbeat[i], cfg.drive_consumer_timeout + max_gap);
    EXPECT_LE(stopped[i] - killed, cfg.drive_consumer_timeout + max_gap);
    EXPECT_GT(stopped[i], killed);
    EXPECT_EQ(drives[i]->heartbeat_timeouts(), 1);
    std::printf("%-18s quick stop %.1f ms after the kill, %.1f ms after the last master heartbeat (limit %.0f + %.1f ms)\n",
                cfg.axes[i].name.c_str(), 1000 * (stopped[i] - killed), 1000 * (stopped[i] - last_heartbeat[i]),
                1000 * cfg.drive_consumer_timeout, 1000 * max_gap);
  }
  // and they brake to a standstill
  for (int k = 0; k < 500; ++k) step();
  for (const auto& d : drives) EXPECT_EQ(d->velocity(), 0) << cia402::state_name(d->state());
}

}  // namespace
}  // namespace kicker
