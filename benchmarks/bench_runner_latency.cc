// bench_runner_latency: the hardware runner's latency — from
// "a camera frame is available" to "this cycle's CAN frames (eight RPDOs
// and the SYNC) are sent", one full Runner::cycle() on the steady clock;
// target p99 ≤ 2 ms on this machine.
//
// Set-up, all in this process and none of it measured:
//   camera   a few hundred 384 × 288 frames of the simulated table rendered
//            ahead into memory (the ball rolling between resting places
//            ahead of the robot's rods, where the Player decides; both
//            teams' rods sliding and turning; Gaussian pixel noise),
//            calibrated as `kicker calibrate` would; fed through a
//            FrameSource of this file to a PolledBallSensor, one per cycle
//   drives   eight FakeCia402Drives on an InProcessBus, ManualClock advanced
//            20 ms between cycles in 1 ms steps, the drives polled
//   selector the AdpAgent of assets/tables/blocked_combined_30h.table,
//            learning on with Dynamic weighting (planning per
//            runner.planning), then the same table with learning off
//
// A cycle is split by the edges it touches, so the runner is measured
// unchanged: the frame source sees when the sensor takes the frame and when
// it asks again (after the detector and the homography), the selector's
// wrapper times choose() and observe(), and the master's CAN port stamps its
// first send and the SYNC. Parts (median, p99, max in µs; the percentiles of
// the parts do not add up to the whole):
//   TPDO read        cycle start → the sensor takes the frame (DriveMaster::read)
//   detection        the frame taken → located (BallDetector + homography)
//   Player+selector  located → first RPDO sent (world model, Player, selector,
//                    SafetySupervisor, setpoints); the selector's share beside
//   CAN write        first RPDO → SYNC sent
//   latency          cycle start → SYNC sent; beside it the thread's CPU time
//                    over the same interval, and how many cycles waited more
//                    than 200 µs for the core (the machine's 2 cores are
//                    shared: a tail above the CPU time is preemption)
//   after write      SYNC → cycle() returns (Dyna planning sweeps, log)
//   supervisor       SafetySupervisor::supervise alone, replayed on a second
//                    instance with the cycle's commands
//   loop work        cycle() and, with the console, its publish and control
//                    pick-up at the cycle boundary (RunnerConsole::after_cycle)
//
// A third run repeats the first with the operator console serving three
// clients (docs/console.md): two pages' event streams (one reading slowly)
// and one client polling the snapshot, the policy and a state's actions as
// fast as it can. Its loop work p99 is set beside the first run's.
// The clients stand for browsers, which run on the operator's machine or at
// least in processes of their own: they run in a child process forked at
// start-up (before any thread exists), at normal priority, and share the
// machine's cores with the loop as a browser on the robot's PC would; the
// console's own server threads run in this process at the priority
// configs/console.json gives them (server_scheduling). --clients-here runs
// the clients as threads of this process instead (as the bench first did);
// --server-scheduling overrides configs/console.json's server_scheduling.
// The loop here runs its cycles back to back (no 20 ms period to sleep
// out), so a SCHED_IDLE server gets only what the rest of the machine
// leaves of the other core: the clients' totals below say how much they
// were served, which is what makes a "with clients" figure mean anything.
// --paced starts each cycle on the control period's boundary instead, as
// the robot's loop runs (a run then takes cycles × period).
//
// --realtime: the learning-off run once more with the loop's thread under
// SCHED_FIFO, memory locked and pinned (runner.realtime, as `kicker run
// --realtime`), right after the same run without, and both p99 side by side;
// then the console's comparison once more under it (learning on, without and
// with the clients), the loop as the robot runs it; what could not be had is
// printed (and those runs are then without it).
//
//   build/benchmarks/bench_runner_latency [--cycles N] [--frames N] [--log FILE] [--clients N] [--clients-here] [--server-scheduling idle|nice|normal] [--realtime] [--paced]
#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "kicker/hardware/camera/pixel_noise.h"
#include "kicker/agents/adp/table_file.h"
#include "kicker/env/world/paths.h"
#include "kicker/hardware/camera/calibrate.h"
#include "kicker/hardware/camera/memory_frame_source.h"
#include "kicker/hardware/camera/sim_frame_source.h"
#include "kicker/hardware/can/in_process_bus.h"
#include "kicker/hardware/drives/canopen.h"
#include "kicker/hardware/drives/fake_cia402_drive.h"
#include "kicker/hardware/drives/rod_axes.h"
#include "kicker/agents/console/console_info.h"
#include "kicker/agents/console/runner_console.h"
#include "kicker/hardware/runner/realtime.h"
#include "kicker/hardware/runner/runner.h"

#include <httplib.h>

#include <atomic>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

namespace {

using namespace kicker;
using SteadyTime = std::chrono::steady_clock::time_point;

SteadyTime now() { return std::chrono::steady_clock::now(); }
double us(SteadyTime a, SteadyTime b) { return std::chrono::duration<double, std::micro>(b - a).count(); }
// this thread's CPU time (µs): beside the steady clock it tells the work of
// a cycle from the time another process had the core (2 shared cores)
double thread_cpu_us() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e6 + static_cast<double>(ts.tv_nsec) / 1e3;
}
double load_average() {
  double l[1] = {0};
  return getloadavg(l, 1) == 1 ? l[0] : NAN;
}

// the instants one cycle passes, stamped by the edges below
struct CycleMarks {
  SteadyTime start, frame_taken, located, first_send, sync_sent, end;
  double cpu_start = 0, cpu_sync = 0;  // thread CPU time (µs) at the start and at the SYNC
  bool taken = false, has_located = false, sent = false, synced = false;
  double selector_us = 0;  // choose() + observe() in this cycle
  int chooses = 0;
  void clear() { *this = CycleMarks{}; }
};

CycleMarks g_marks;

// ---- the edges

// frames held in memory: the background frames once, then the play frames
// round and round; one frame is available per cycle (offer()), stamped with
// the runner's clock
class BenchFrameSource final : public FrameSource {
 public:
  BenchFrameSource(std::vector<cv::Mat> background, std::vector<cv::Mat> play, const Clock& clock)
      : background_(std::move(background)), play_(std::move(play)), clock_(clock) {}

  void offer() { available_ = true; }
  std::optional<Frame> next() override {
    if (!available_) {
      if (g_marks.taken && !g_marks.has_located) {
        g_marks.located = now();  // the sensor asks again: the frame is located
        g_marks.has_located = true;
      }
      return std::nullopt;
    }
    available_ = false;
    Frame f;
    f.image = delivered_ < static_cast<std::int64_t>(background_.size())
                  ? background_[static_cast<std::size_t>(delivered_)]
                  : play_[static_cast<std::size_t>(delivered_ - static_cast<std::int64_t>(background_.size())) %
                          play_.size()];
    f.time = clock_.now();
    f.index = delivered_++;
    g_marks.frame_taken = now();
    g_marks.taken = true;
    return f;
  }
  bool ended() const override { return false; }

 private:
  std::vector<cv::Mat> background_, play_;
  const Clock& clock_;
  bool available_ = false;
  std::int64_t delivered_ = 0;
};

// the master's port on the bus: stamps its first send and the SYNC
class StampingPort final : public CanTransport {
 public:
  explicit StampingPort(std::unique_ptr<CanTransport> inner) : inner_(std::move(inner)) {}
  SendStatus send(const CanFrame& frame, double deadline) override {
    if (g_marks.has_located && !g_marks.sent) {  // not the heartbeat poll() sends within read()
      g_marks.first_send = now();
      g_marks.sent = true;
    }
    const SendStatus s = inner_->send(frame, deadline);
    if (frame.id == canopen::kSyncId) {
      g_marks.sync_sent = now();
      g_marks.cpu_sync = thread_cpu_us();
      g_marks.synced = true;
    }
    return s;
  }
  CanEvent receive(double timeout) override { return inner_->receive(timeout); }
  BusState bus_state() const override { return inner_->bus_state(); }
  const Clock& clock() const override { return inner_->clock(); }

 private:
  std::unique_ptr<CanTransport> inner_;
};

// the agent as the Runner's selector, timed
class TimedSelector final : public Selector {
 public:
  explicit TimedSelector(Selector& inner) : inner_(inner) {}
  MdpAction choose(MdpState state, const ActionMask& mask) override {
    const SteadyTime t0 = now();
    const MdpAction a = inner_.choose(state, mask);
    g_marks.selector_us += us(t0, now());
    ++g_marks.chooses;
    return a;
  }
  void observe(const Transition& t) override {
    const SteadyTime t0 = now();
    inner_.observe(t);
    g_marks.selector_us += us(t0, now());
  }

 private:
  Selector& inner_;
};

// ---- the frames

struct RenderedCamera {
  std::vector<cv::Mat> calibration, background, play;
};


// the ball rolls from one resting place to the next and lies still there
// for half a second (a decision point of the Player: just ahead of one of
// the robot's rods, in its kick-able band), round a closed tour; the rods
// of both teams slide and turn up to ±60° all the while
RenderedCamera render_camera(const CameraConfig& camera, int play_frames, double pixel_noise) {
  SimConfig sc = SimConfig::load(data_path("configs/sim.json"));
  sc.camera.noise_sigma = 0;
  sc.camera.drop_probability = 0;
  SimTable sim(sc);
  sim.reset(1);
  const TableConfig& t = sim.table();
  cv::RNG rng(7);
  RenderedCamera r;
  r.calibration = render_calibration_frames(sim, camera, camera.detector.background.frames);
  for (cv::Mat& f : r.calibration) add_pixel_noise(f, pixel_noise, rng);

  SimFrameSource source(sim);
  for (int i = 0; i < kRodsPerTeam; ++i) {  // the empty table of play: rods centred and vertical
    sim.place_rod(Team::Robot, static_cast<RodRole>(i), 0, 0);
    sim.place_rod(Team::Opponent, static_cast<RodRole>(i), 0, 0);
  }
  sim.place_ball({0, 0, 10.0});
  for (int i = 0; i < camera.detector.background.frames; ++i) {
    r.background.push_back(source.next()->image);
    add_pixel_noise(r.background.back(), pixel_noise, rng);
  }

  // resting places: ahead of each robot rod, on alternate sides of the field
  std::vector<Vec2> rests;
  const int roll = 25, rest = 25;  // frames
  const int places = std::max(2, play_frames / (roll + rest));
  for (int i = 0; i < places; ++i) {
    const RodRole role = static_cast<RodRole>((places - 1 - i) % kRodsPerTeam);  // attacker first
    const double y = (i % 2 ? 1 : -1) * (0.05 + 0.07 * ((i / 2) % 3));
    rests.push_back({t.rod_type(role).x + 0.012, y});
  }
  for (int k = 0; k < play_frames; ++k) {
    const double ph = 2 * std::numbers::pi * k / play_frames;
    for (int team = 0; team < 2; ++team)
      for (int i = 0; i < kRodsPerTeam; ++i) {
        const RodRole role = static_cast<RodRole>(i);
        const double p = ph * (2 + i) + team + 0.7 * i;
        sim.place_rod(static_cast<Team>(team), role, 0.8 * t.rod_type(role).travel * std::sin(p),
                      std::numbers::pi / 3 * std::sin(2 * p));
      }
    const int seg = std::min(places - 1, k / (roll + rest)), in = k - seg * (roll + rest);
    const Vec2 from = rests[static_cast<std::size_t>((seg + places - 1) % places)],
               to = rests[static_cast<std::size_t>(seg)];
    const double u = in < roll ? 0.5 - 0.5 * std::cos(std::numbers::pi * in / roll) : 1.0;  // eased roll
    sim.place_ball({from.x + u * (to.x - from.x), from.y + u * (to.y - from.y), t.ball.radius});
    r.play.push_back(source.next()->image);
    add_pixel_noise(r.play.back(), pixel_noise, rng);
  }
  return r;
}

// ---- statistics

struct Summary {
  double median = 0, p99 = 0, max = 0;
};

Summary summarize(std::vector<double> v) {
  Summary s;
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  auto at = [&](double q) { return v[static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())) - 1)]; };
  s.median = at(0.5);
  s.p99 = at(0.99);
  s.max = v.back();
  return s;
}

void print_row(const char* name, const std::vector<double>& v) {
  const Summary s = summarize(v);
  std::printf("  %-40s %9.1f %9.1f %9.1f\n", name, s.median, s.p99, s.max);
}

// ---- one measured run

struct Options {
  int cycles = 3000;
  int frames = 400;
  double pixel_noise = 2.0;
  std::string log;
  int clients = 3;  // console clients in the third run
  bool clients_here = false;  // the clients as threads of this process, not a child process
  std::string server_scheduling;  // overrides configs/console.json's (idle, nice, normal)
  bool realtime = false;
  bool paced = false;  // each cycle starts on the control period's boundary, as on the robot
};

// console clients, each on its own thread until stop: even ones stream
// /api/stream (the second of them reading slowly), odd ones poll
struct ConsoleClients {
  std::atomic<bool> stop{false};
  std::atomic<std::int64_t> bytes{0}, requests{0};
  std::vector<std::thread> threads;
  ConsoleClients(int port, int n) {
    for (int i = 0; i < n; ++i)
      threads.emplace_back([this, port, i] {
        httplib::Client c("127.0.0.1", port);
        c.set_read_timeout(1, 0);
        while (!stop) {
          if (i % 2 == 0) {
            c.Get("/api/stream", [&](const char*, std::size_t len) {
              bytes += static_cast<std::int64_t>(len);
              if (i == 2) std::this_thread::sleep_for(std::chrono::milliseconds(50));  // a slow reader
              return !stop.load();
            });
          } else {
            for (const char* path : {"/api/snapshot", "/api/policy", "/api/state?state=OpponentAttacker"})
              if (auto r = c.Get(path)) bytes += static_cast<std::int64_t>(r->body.size()), ++requests;
          }
        }
      });
  }
  ~ConsoleClients() {
    stop = true;
    for (std::thread& t : threads) t.join();
  }
};

// what the clients got
struct ClientTotals {
  long long bytes = 0, requests = 0;
};

// the clients in a child process forked before any thread exists: start()
// and stop() are lines on a pipe ("start PORT N", "stop"); the child answers
// stop with its totals
class ClientProcess {
 public:
  ClientProcess() {
    int down[2], up[2];
    if (pipe(down) != 0 || pipe(up) != 0) std::perror("bench_runner_latency: pipe"), std::exit(1);
    pid_ = fork();
    if (pid_ < 0) std::perror("bench_runner_latency: fork"), std::exit(1);
    if (pid_ == 0) {
      close(down[1]);
      close(up[0]);
      serve(down[0], up[1]);
      _exit(0);
    }
    close(down[0]);
    close(up[1]);
    to_ = fdopen(down[1], "w");
    from_ = fdopen(up[0], "r");
  }
  ~ClientProcess() {
    std::fclose(to_);  // end of file: the child exits
    std::fclose(from_);
    waitpid(pid_, nullptr, 0);
  }
  void start(int port, int n) {
    std::fprintf(to_, "start %d %d\n", port, n);
    std::fflush(to_);
    char line[64];
    if (!std::fgets(line, sizeof line, from_)) std::fprintf(stderr, "bench_runner_latency: the clients' process is gone\n");
  }
  ClientTotals stop() {
    std::fprintf(to_, "stop\n");
    std::fflush(to_);
    ClientTotals t;
    char line[64];
    if (!std::fgets(line, sizeof line, from_) || std::sscanf(line, "%lld %lld", &t.bytes, &t.requests) != 2)
      std::fprintf(stderr, "bench_runner_latency: no totals from the clients' process\n");
    return t;
  }

 private:
  static void serve(int in_fd, int out_fd) {
    FILE* in = fdopen(in_fd, "r");
    FILE* out = fdopen(out_fd, "w");
    char line[64];
    std::unique_ptr<ConsoleClients> clients;
    while (std::fgets(line, sizeof line, in)) {
      int port = 0, n = 0;
      if (std::sscanf(line, "start %d %d", &port, &n) == 2) {
        clients = std::make_unique<ConsoleClients>(port, n);
        std::fprintf(out, "started\n");
      } else if (clients) {
        const ClientTotals t{clients->bytes.load(), clients->requests.load()};
        clients.reset();
        std::fprintf(out, "%lld %lld\n", t.bytes, t.requests);
      }
      std::fflush(out);
    }
  }
  pid_t pid_ = -1;
  FILE* to_ = nullptr;
  FILE* from_ = nullptr;
};

struct RunResult {
  Summary work;      // loop work: cycle() + the console's boundary (steady clock)
  Summary work_cpu;  // the same, the thread's CPU time
  Summary latency;   // camera frame to command
};

RunResult run(const char* title, bool learning, const RunnerConfig& base, const RenderedCamera& camera,
              const Calibration& calibration, const Options& opt, int console_clients = 0,
              ClientProcess* client_process = nullptr) {
  // the selector, as `kicker run --table T [--learn dynamic]` builds it
  const std::filesystem::path table_file = data_path("assets/tables/blocked_combined_30h.table");
  TableData data = load_table(table_file);
  MdpModel model(data.form);
  RunnerConfig config = base;
  AdpConfig adp = data.config;
  if (learning) adp.weighting = Weighting::Dynamic;
  AdpAgent agent(model, adp, data.rewards, 1);
  data.apply_to(agent);
  agent.iterate_offline();
  agent.set_learning(learning);
  config.player = data.player;
  config.adp = adp;
  TimedSelector selector(agent);

  // the drives
  ManualClock clock(0.0);
  InProcessBus bus(clock);
  StampingPort port(bus.attach("master"));
  std::vector<std::unique_ptr<CanTransport>> ports;
  std::vector<std::unique_ptr<FakeCia402Drive>> drives;
  for (const AxisConfig& a : config.drives.axes) {
    ports.push_back(bus.attach(a.name));
    drives.push_back(std::make_unique<FakeCia402Drive>(
        FakeCia402Drive::params_for(a, a.kind == AxisKind::Slide ? 1.4 : 0.003), *ports.back()));
  }
  DriveMaster master(config.drives, port);
  auto between_cycles = [&] {
    const int steps = static_cast<int>(std::lround(config.period / 0.001));
    for (int k = 0; k < steps; ++k) {
      clock.advance(0.001);
      for (auto& d : drives) d->poll();
    }
  };

  // the camera
  BenchFrameSource frames(camera.background, camera.play, clock);
  BallLocator locator(config.camera.detector, calibration);
  PolledBallSensor sensor(frames, locator, clock);

  std::unique_ptr<RunLog> log;
  if (!opt.log.empty()) log = std::make_unique<RunLog>(opt.log, static_cast<std::size_t>(config.log_queue));
  // the console, as `--console` starts it, with its clients
  std::unique_ptr<ConsoleServer> server;
  std::unique_ptr<DecisionWatch> watch;
  if (console_clients > 0) {
    ConsoleConfig cc = ConsoleConfig::load(data_path("configs/console.json"));
    if (opt.server_scheduling == "idle") cc.server_scheduling = ConsoleConfig::Scheduling::Idle;
    if (opt.server_scheduling == "nice") cc.server_scheduling = ConsoleConfig::Scheduling::Nice;
    if (opt.server_scheduling == "normal") cc.server_scheduling = ConsoleConfig::Scheduling::Normal;
    server = std::make_unique<ConsoleServer>(cc, ConsoleAddress{"127.0.0.1", 0}, model,
                                             console_info(config.table, model, {"bench", "bench", {}, false}));
    watch = std::make_unique<DecisionWatch>(selector);
  }
  Runner runner(config, model, master, sensor, clock, watch ? static_cast<Selector&>(*watch) : selector, &agent,
                log.get());
  std::unique_ptr<RunnerConsole> console;
  if (server)
    console = std::make_unique<RunnerConsole>(*server, runner, *watch, &agent, ConsoleHooks{},
                                              ConsoleConfig::load(data_path("configs/console.json")).policy_every);
  std::unique_ptr<ConsoleClients> clients;
  if (server && client_process) client_process->start(server->port(), console_clients);
  else if (server) clients = std::make_unique<ConsoleClients>(server->port(), console_clients);
  runner.start();
  while (!runner.playing()) {
    frames.offer();
    runner.cycle();
    between_cycles();
  }
  const std::int64_t boot = runner.stats().boot_cycles;
  for (int i = 0; i < 100; ++i) {  // warm-up: background learned, the Player under way
    frames.offer();
    runner.cycle();
    between_cycles();
  }

  SafetySupervisor replay(config.safety, config.drives);
  std::vector<double> read, detect, player, sel, write, latency, after, whole, supervise, latency_decision,
      latency_other, latency_cpu, work, work_cpu, boundary;
  int preempted = 0;  // cycles whose latency exceeds their CPU time by more than 200 µs
  const double load_before = load_average();
  int incomplete = 0, found = 0, replay_active = 0;
  const RunnerStats before = runner.stats();
  SteadyTime next_period = now();
  for (int c = 0; c < opt.cycles; ++c) {
    if (opt.paced) {
      next_period += std::chrono::duration_cast<SteadyTime::duration>(std::chrono::duration<double>(config.period));
      std::this_thread::sleep_until(next_period);
    }
    frames.offer();
    g_marks.clear();
    g_marks.cpu_start = thread_cpu_us();
    g_marks.start = now();
    runner.cycle();
    g_marks.end = now();
    if (console) {
      const SteadyTime b0 = now();
      console->after_cycle();
      boundary.push_back(us(b0, now()));
    }
    work.push_back(us(g_marks.start, now()));
    work_cpu.push_back(thread_cpu_us() - g_marks.cpu_start);
    const CycleMarks m = g_marks;
    if (!(m.taken && m.has_located && m.sent && m.synced)) {
      ++incomplete;
    } else {
      read.push_back(us(m.start, m.frame_taken));
      detect.push_back(us(m.frame_taken, m.located));
      player.push_back(us(m.located, m.first_send));
      sel.push_back(m.selector_us);
      write.push_back(us(m.first_send, m.sync_sent));
      latency.push_back(us(m.start, m.sync_sent));
      latency_cpu.push_back(m.cpu_sync - m.cpu_start);
      if (latency.back() - latency_cpu.back() > 200) ++preempted;
      (m.chooses > 0 ? latency_decision : latency_other).push_back(latency.back());
      after.push_back(us(m.sync_sent, m.end));
      whole.push_back(us(m.start, m.end));
    }
    if (sensor.reading().ball) ++found;

    // the supervisor alone, on the same commands and inputs
    SafetyInputs in;
    in.time = clock.now();
    in.last_frame = sensor.reading().last_frame;
    in.last_ball = sensor.reading().last_ball;
    in.bus = master.bus_state();
    for (int i = 0; i < kAxes; ++i) in.health[static_cast<std::size_t>(i)] = master.axis(i).health();
    in.rods = rod_states_at(master, clock.now(), config.encoder_max_age);
    const RodCommands cmd = runner.last_decision().commands;
    const SteadyTime s0 = now();
    const SafetyDecision d = replay.supervise(&cmd, in);
    supervise.push_back(us(s0, now()));
    replay_active += d.state == SafetyState::Active;

    between_cycles();
  }
  const RunnerStats& after_stats = runner.stats();

  std::printf("\n%s\n", title);
  std::printf("  %d cycles measured after %lld boot cycles and 100 warm-up cycles; %lld decisions, %lld transitions,\n",
              opt.cycles, static_cast<long long>(boot), static_cast<long long>(after_stats.decisions - before.decisions),
              static_cast<long long>(after_stats.transitions - before.transitions));
  std::printf("  ball found in %.1f %% of the frames, %lld policy changes, %lld player errors, safety %s, %d cycles "
              "without all marks\n",
              100.0 * found / opt.cycles, static_cast<long long>(after_stats.policy_changes - before.policy_changes),
              static_cast<long long>(after_stats.player_errors - before.player_errors),
              safety_state_name(runner.supervisor().state()), incomplete);
  std::printf("  load average %.2f before, %.2f after (2 cores, shared); %d cycles waited > 200 us for the core\n",
              load_before, load_average(), preempted);
  std::printf("  %-40s %9s %9s %9s\n", "(us)", "median", "p99", "max");
  print_row("TPDO read (DriveMaster::read)", read);
  print_row("detection + homography", detect);
  print_row("Player + selector + supervisor", player);
  print_row("  of which the selector (choose, observe)", sel);
  print_row("CAN write (8 RPDOs + SYNC)", write);
  print_row("frame available -> SYNC sent", latency);
  print_row("  its thread CPU time", latency_cpu);
  print_row("  cycles with a decision", latency_decision);
  print_row("  cycles without", latency_other);
  print_row("after the SYNC (planning sweeps, log)", after);
  print_row("whole cycle()", whole);
  print_row("supervisor alone (replayed)", supervise);
  print_row(console ? "loop work (cycle + console boundary)" : "loop work (cycle)", work);
  print_row("  its thread CPU time", work_cpu);
  if (console) print_row("  of which the console boundary", boundary);
  if (server) {
    ClientTotals got;
    if (clients) got = {clients->bytes.load(), clients->requests.load()};
    else got = client_process->stop();
    std::printf("  console: %d clients (%s) got %.1f MB in %lld polls and their streams; %llu publishes skipped (a reader\n"
                "  held the snapshot); %llu snapshots serialized; server threads %s\n",
                console_clients, clients ? "threads of this process" : "a process of their own",
                static_cast<double>(got.bytes) / 1e6, got.requests,
                static_cast<unsigned long long>(server->snapshots().skipped()),
                static_cast<unsigned long long>(server->snapshot_serializations()), server->scheduling().c_str());
  }
  std::printf("  (the replayed supervisor was Active in %d of the %d cycles)\n", replay_active, opt.cycles);
  const Summary l = summarize(latency);
  std::printf("  latency p99 %.1f us against the target p99 <= 2000 us: %s (%zu decision cycles)\n", l.p99,
              l.p99 <= 2000 ? "met" : "NOT met", latency_decision.size());
  clients.reset();
  console.reset();
  return {summarize(work), summarize(work_cpu), l};
}

int parse_int(const char* flag, const char* value) {
  char* end = nullptr;
  const long v = value ? std::strtol(value, &end, 10) : 0;
  if (!value || *end != '\0' || v <= 0 || v > 10'000'000) {
    std::fprintf(stderr, "bench_runner_latency: %s needs a positive integer\n", flag);
    std::exit(2);
  }
  return static_cast<int>(v);
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const char* v = i + 1 < argc ? argv[i + 1] : nullptr;
    if (a == "--cycles") opt.cycles = parse_int("--cycles", v), ++i;
    else if (a == "--frames") opt.frames = parse_int("--frames", v), ++i;
    else if (a == "--log" && v) opt.log = v, ++i;
    else if (a == "--realtime") opt.realtime = true;
    else if (a == "--paced") opt.paced = true;
    else if (a == "--clients") opt.clients = parse_int("--clients", v), ++i;
    else if (a == "--clients-here") opt.clients_here = true;
    else if (a == "--server-scheduling" && v && (std::string(v) == "idle" || std::string(v) == "nice" || std::string(v) == "normal"))
      opt.server_scheduling = v, ++i;
    else {
      std::fprintf(stderr, "usage: bench_runner_latency [--cycles N] [--frames N] [--log FILE] [--clients N] [--clients-here] [--server-scheduling idle|nice|normal] [--realtime] [--paced]\n");
      return 2;
    }
  }
  // the clients' process first, while this one has a single thread
  std::unique_ptr<ClientProcess> client_process;
  if (!opt.clients_here) client_process = std::make_unique<ClientProcess>();
  const RunnerConfig config = RunnerConfig::load(data_path("configs/hardware.json"));
  const SteadyTime r0 = now();
  RenderedCamera camera = render_camera(config.camera, opt.frames, opt.pixel_noise);
  MemoryFrameSource calibration_frames(camera.calibration);
  const Calibration calibration = calibrate_from_frames(calibration_frames, config.camera);
  std::printf("bench_runner_latency: %d frames of %dx%d rendered and calibrated (rms %.2f mm) in %.1f s; "
              "pixel noise sigma %.1f\n",
              opt.frames, camera.play.front().cols, camera.play.front().rows, 1e3 * calibration.rms,
              us(r0, now()) / 1e6, opt.pixel_noise);
  const RunResult alone = run("learning on, Dynamic weighting (blocked_combined_30h.table; planning: sweeps per cycle "
                              "and to convergence at a decision)",
                              true, config, camera, calibration, opt);
  const RunResult plain =
      run("learning off (blocked_combined_30h.table, its converged policy)", false, config, camera, calibration, opt);
  const std::string title = "learning on, as the first run, with the console serving " + std::to_string(opt.clients) +
                            " clients";
  const RunResult served = run(title.c_str(), true, config, camera, calibration, opt, opt.clients, client_process.get());
  const double ratio = served.work.p99 / alone.work.p99;
  std::printf("\nconsole: loop work p99 %.1f us with %d clients against %.1f us without: %+.1f %% (target within 10 %%: %s)\n",
              served.work.p99, opt.clients, alone.work.p99, 100 * (ratio - 1), ratio <= 1.10 ? "met" : "NOT met");
  const double cpu_ratio = served.work_cpu.p99 / alone.work_cpu.p99;
  std::printf("console: its thread CPU time p99 %.1f us with %d clients against %.1f us without: %+.1f %% (%s)\n",
              served.work_cpu.p99, opt.clients, alone.work_cpu.p99, 100 * (cpu_ratio - 1),
              cpu_ratio <= 1.10 ? "within 10 %" : "NOT within 10 %");
  if (opt.realtime) {
    const RealtimeResult rt = enter_realtime({config.realtime.priority, config.realtime.cpu});
    std::printf("\n--realtime (runner.realtime):\n%s", rt.report.c_str());
    const RunResult fast = run("learning off, --realtime", false, config, camera, calibration, opt);
    // the console's comparison again, the loop as the robot runs it
    const RunResult alone_rt = run("learning on, --realtime", true, config, camera, calibration, opt);
    const std::string title_rt = title + ", --realtime";
    const RunResult served_rt =
        run(title_rt.c_str(), true, config, camera, calibration, opt, opt.clients, client_process.get());
    leave_realtime();
    std::printf("\nlatency p99 without --realtime %.1f us, with it %.1f us (ratio %.2f, same run%s)\n", plain.latency.p99,
                fast.latency.p99, fast.latency.p99 / plain.latency.p99, rt.all() ? "" : "; not everything asked for was granted, see above");
    const double ratio_rt = served_rt.work.p99 / alone_rt.work.p99;
    std::printf("console, --realtime: loop work p99 %.1f us with %d clients against %.1f us without: %+.1f %% (target "
                "within 10 %%: %s)\n",
                served_rt.work.p99, opt.clients, alone_rt.work.p99, 100 * (ratio_rt - 1), ratio_rt <= 1.10 ? "met" : "NOT met");
  }
  return 0;
}
