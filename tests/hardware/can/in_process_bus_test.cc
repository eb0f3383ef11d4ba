// InProcessBus: broadcast delivery on the bus clock, and every kind of fault
// of the fault plan (drop, delay, duplicate, reorder, forced bus-off and
// error-passive, full transmit queue), deterministic under a fixed seed.
#include "kicker/hardware/can/in_process_bus.h"

#include <gtest/gtest.h>

#include <thread>

#include "can_test_util.h"

namespace kicker {
namespace {

using test::next_frame;

struct Rig {
  ManualClock clock{10.0};
  InProcessBus bus{clock};
  std::unique_ptr<CanTransport> a = bus.attach("master");
  std::unique_ptr<CanTransport> b = bus.attach("drive");
  std::unique_ptr<CanTransport> c = bus.attach("logger");
};

CanFrame frame(std::uint32_t id, std::uint8_t first = 0) { return CanFrame::make(id, {first}); }

TEST(InProcessBus, EveryOtherPortReceivesAFrameButNotTheSender) {
  Rig r;
  ASSERT_EQ(r.a->send(frame(0x123, 7), r.clock.now()), SendStatus::Sent);
  CanFrame got_b = next_frame(*r.b), got_c = next_frame(*r.c);
  EXPECT_EQ(got_b.id, 0x123u);
  EXPECT_EQ(got_b.data[0], 7);
  EXPECT_EQ(got_c.id, 0x123u);
  EXPECT_EQ(r.a->receive(0).kind, CanEvent::Kind::None);
  EXPECT_EQ(r.b->receive(0).kind, CanEvent::Kind::None);
}

TEST(InProcessBus, FramesArriveInSendOrderStampedWithBusTime) {
  Rig r;
  r.a->send(frame(0x100), r.clock.now());
  r.clock.advance(0.001);
  r.a->send(frame(0x101), r.clock.now());
  r.b->send(frame(0x102), r.clock.now());  // the sender's own frame does not come back to it
  CanFrame f1 = next_frame(*r.c), f2 = next_frame(*r.c), f3 = next_frame(*r.c);
  EXPECT_EQ(f1.id, 0x100u);
  EXPECT_DOUBLE_EQ(f1.timestamp, 10.0);
  EXPECT_EQ(f2.id, 0x101u);
  EXPECT_DOUBLE_EQ(f2.timestamp, 10.001);
  EXPECT_EQ(f3.id, 0x102u);
  EXPECT_EQ(next_frame(*r.b).id, 0x100u);
  EXPECT_EQ(next_frame(*r.b).id, 0x101u);
  EXPECT_EQ(r.b->receive(0).kind, CanEvent::Kind::None);
}

TEST(InProcessBus, InvalidFramesAreRefused) {
  Rig r;
  CanFrame f = frame(0x900);  // 12 bits in a standard id
  EXPECT_EQ(r.a->send(f, r.clock.now()), SendStatus::Invalid);
  EXPECT_EQ(r.b->receive(0).kind, CanEvent::Kind::None);
  EXPECT_EQ(r.bus.stats().refused, 1u);
}

TEST(InProcessBus, DropLosesMatchingFramesUpToItsCount) {
  Rig r;
  FaultRule drop;
  drop.kind = FaultKind::Drop;
  drop.id = 0x181;
  drop.count = 2;
  r.bus.set_fault_plan(FaultPlan{}.add(drop));
  for (int i = 0; i < 4; ++i) EXPECT_EQ(r.a->send(frame(0x181, static_cast<std::uint8_t>(i)), 10.0), SendStatus::Sent);
  r.a->send(frame(0x182), 10.0);  // another id passes
  EXPECT_EQ(next_frame(*r.b).data[0], 2);
  EXPECT_EQ(next_frame(*r.b).data[0], 3);
  EXPECT_EQ(next_frame(*r.b).id, 0x182u);
  EXPECT_EQ(r.b->receive(0).kind, CanEvent::Kind::None);
  EXPECT_EQ(r.bus.stats().dropped, 2u);
}

TEST(InProcessBus, DropOnlyInsideItsTimeWindow) {
  Rig r;
  FaultRule drop;
  drop.kind = FaultKind::Drop;
  drop.start = 10.5;
  drop.end = 11.0;
  r.bus.set_fault_plan(FaultPlan{}.add(drop));
  r.a->send(frame(1), r.clock.now());
  r.clock.set(10.7);
  r.a->send(frame(2), r.clock.now());
  r.clock.set(11.0);
  r.a->send(frame(3), r.clock.now());
  EXPECT_EQ(next_frame(*r.b).id, 1u);
  EXPECT_EQ(next_frame(*r.b).id, 3u);
  EXPECT_EQ(r.b->receive(0).kind, CanEvent::Kind::None);
}

TEST(InProcessBus, DropWithProbabilityIsReproducibleForASeed) {
  auto run = [](std::uint64_t seed) {
    ManualClock clock;
    FaultRule drop;
    drop.kind = FaultKind::Drop;
    drop.probability = 0.3;
    InProcessBus bus(clock, FaultPlan{}.add(drop), seed);
    auto a = bus.attach("a"), b = bus.attach("b");
    std::string pattern;
    for (int i = 0; i < 200; ++i) {
      a->send(frame(0x10), 0);
      pattern += b->receive(0).kind == CanEvent::Kind::Frame ? '1' : '0';
    }
    return pattern;
  };
  const std::string p1 = run(7);
  EXPECT_EQ(p1, run(7));
  EXPECT_NE(p1, run(8));
  const auto lost = std::count(p1.begin(), p1.end(), '0');
  EXPECT_GT(lost, 40);  // 60 expected
  EXPECT_LT(lost, 80);
}

TEST(InProcessBus, DelayedFrameArrivesOnlyWhenTheClockHasPassedTheDelay) {
  Rig r;
  FaultRule delay;
  delay.kind = FaultKind::Delay;
  delay.id = 0x701;
  delay.delay = 0.005;
  r.bus.set_fault_plan(FaultPlan{}.add(delay));
  r.a->send(frame(0x701), r.clock.now());
  r.a->send(frame(0x702), r.clock.now());
  EXPECT_EQ(next_frame(*r.b).id, 0x702u);  // the undelayed one overtakes
  EXPECT_EQ(r.b->receive(0).kind, CanEvent::Kind::None);
  r.clock.advance(0.004);
  EXPECT_EQ(r.b->receive(0).kind, CanEvent::Kind::None);
  r.clock.advance(0.001);
  CanFrame late = next_frame(*r.b);
  EXPECT_EQ(late.id, 0x701u);
  EXPECT_NEAR(late.timestamp, 10.005, 1e-12);
  EXPECT_EQ(r.bus.stats().delayed, 1u);
}

TEST(InProcessBus, DuplicateDeliversTwice) {
  Rig r;
  FaultRule dup;
  dup.kind = FaultKind::Duplicate;
  dup.count = 1;
  r.bus.set_fault_plan(FaultPlan{}.add(dup));
  r.a->send(frame(0x80), 10.0);
  r.a->send(frame(0x81), 10.0);
  EXPECT_EQ(next_frame(*r.b).id, 0x80u);
  EXPECT_EQ(next_frame(*r.b).id, 0x80u);
  EXPECT_EQ(next_frame(*r.b).id, 0x81u);
  EXPECT_EQ(r.b->receive(0).kind, CanEvent::Kind::None);
  EXPECT_EQ(r.bus.stats().duplicated, 1u);
}

TEST(InProcessBus, ReorderSwapsAFrameWithTheNextOne) {
  Rig r;
  FaultRule swap;
  swap.kind = FaultKind::Reorder;
  swap.id = 0x201;
  swap.count = 1;
  r.bus.set_fault_plan(FaultPlan{}.add(swap));
  r.a->send(frame(0x201), 10.0);
  EXPECT_EQ(r.b->receive(0).kind, CanEvent::Kind::None);  // held back
  r.a->send(frame(0x080), 10.0);
  r.a->send(frame(0x202), 10.0);
  EXPECT_EQ(next_frame(*r.b).id, 0x080u);
  EXPECT_EQ(next_frame(*r.b).id, 0x201u);
  EXPECT_EQ(next_frame(*r.b).id, 0x202u);
  EXPECT_EQ(r.bus.stats().reordered, 1u);
}

TEST(InProcessBus, ForcedBusOffRefusesSendsSilencesThePortAndIsReportedAsEvents) {
  Rig r;
  FaultRule off;
  off.kind = FaultKind::ForceState;
  off.state = BusState::BusOff;
  off.port = "master";
  off.start = 10.1;
  off.end = 10.2;
  r.bus.set_fault_plan(FaultPlan{}.add(off));
  EXPECT_EQ(r.a->bus_state(), BusState::Active);
  r.clock.set(10.15);
  EXPECT_EQ(r.a->bus_state(), BusState::BusOff);
  EXPECT_EQ(r.b->bus_state(), BusState::Active);  // only the named port
  EXPECT_EQ(r.a->send(frame(0x10), 10.15), SendStatus::BusOff);
  r.b->send(frame(0x11), 10.15);  // the bus-off node hears nothing
  CanEvent e = r.a->receive(0);
  ASSERT_EQ(e.kind, CanEvent::Kind::BusState);
  EXPECT_EQ(e.state, BusState::BusOff);
  EXPECT_EQ(r.a->receive(0).kind, CanEvent::Kind::None);
  EXPECT_EQ(next_frame(*r.c).id, 0x11u);
  EXPECT_EQ(r.c->receive(0).kind, CanEvent::Kind::None);  // nothing from the bus-off sender
  r.clock.set(10.2);
  e = r.a->receive(0);
  ASSERT_EQ(e.kind, CanEvent::Kind::BusState);
  EXPECT_EQ(e.state, BusState::Active);
  EXPECT_EQ(r.a->send(frame(0x12), 10.2), SendStatus::Sent);
  EXPECT_EQ(next_frame(*r.b).id, 0x12u);
}

TEST(InProcessBus, ForcedErrorPassiveIsReportedWhileFramesStillFlow) {
  Rig r;
  FaultRule passive;
  passive.kind = FaultKind::ForceState;
  passive.state = BusState::Passive;
  r.bus.set_fault_plan(FaultPlan{}.add(passive));
  EXPECT_EQ(r.a->bus_state(), BusState::Passive);
  EXPECT_EQ(r.a->send(frame(0x33), 10.0), SendStatus::Sent);
  CanEvent e = r.b->receive(0);
  ASSERT_EQ(e.kind, CanEvent::Kind::BusState);
  EXPECT_EQ(e.state, BusState::Passive);
  EXPECT_EQ(next_frame(*r.b).id, 0x33u);
}

TEST(InProcessBus, FullTransmitQueueTimesOutBeforeItDrainsAndSendsWhenTheDeadlineAllows) {
  Rig r;
  FaultRule full;
  full.kind = FaultKind::TxQueueFull;
  full.port = "master";
  full.start = 10.0;
  full.end = 10.01;
  r.bus.set_fault_plan(FaultPlan{}.add(full));
  EXPECT_EQ(r.a->send(frame(0x200), 10.005), SendStatus::Timeout);  // deadline before the queue drains
  EXPECT_EQ(r.b->receive(0).kind, CanEvent::Kind::None);
  EXPECT_EQ(r.b->send(frame(0x201), 10.0), SendStatus::Sent);       // another node's queue is fine
  EXPECT_EQ(r.a->send(frame(0x202), 10.02), SendStatus::Sent);      // goes out when the queue drains
  EXPECT_EQ(r.c->receive(0).kind, CanEvent::Kind::Frame);           // 0x201
  EXPECT_EQ(r.c->receive(0).kind, CanEvent::Kind::None);            // 0x202 not yet
  r.clock.set(10.01);
  CanFrame f = next_frame(*r.c);
  EXPECT_EQ(f.id, 0x202u);
  EXPECT_DOUBLE_EQ(f.timestamp, 10.01);
  EXPECT_EQ(r.bus.stats().refused, 1u);
}

TEST(InProcessBus, DetachedPortsReceiveNothingMore) {
  Rig r;
  r.c.reset();
  EXPECT_EQ(r.a->send(frame(0x1), 10.0), SendStatus::Sent);
  EXPECT_EQ(r.bus.stats().delivered, 1u);  // only to b
}

TEST(InProcessBus, OnASteadyClockReceiveWaitsForAFrameFromAnotherThread) {
  SteadyClock clock;
  InProcessBus bus(clock);
  auto a = bus.attach("a"), b = bus.attach("b");
  std::thread sender([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    a->send(frame(0x42), clock.now());
  });
  CanEvent e = b->receive(2.0);
  sender.join();
  ASSERT_EQ(e.kind, CanEvent::Kind::Frame);
  EXPECT_EQ(e.frame.id, 0x42u);
  const double t0 = clock.now();
  EXPECT_EQ(b->receive(0.03).kind, CanEvent::Kind::None);  // and times out when nothing comes
  EXPECT_GE(clock.now() - t0, 0.025);
}

}  // namespace
}  // namespace kicker
