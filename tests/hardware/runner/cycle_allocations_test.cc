// The runner's cycle allocates nothing after start-up: a counting allocator
// (global operator new replaced in this test program) counts the heap
// allocations made by the loop's thread inside Runner::cycle() over 1,000
// cycles of play after a warm-up — the observation path (encoders, the
// camera's fix), the Player and its selector, the SafetySupervisor, the
// command path (RPDOs, SYNC) and the run log (a line per cycle). The world
// between cycles (the emulated drives) is not counted. On the first counted
// allocation the test prints where it came from. Not in the sanitized build
// (AddressSanitizer owns operator new there).
#include <execinfo.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <new>

#include "kicker/agents/adp/table_file.h"
#include "runner_rig.h"

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define KICKER_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define KICKER_ASAN 1
#endif

namespace {
thread_local bool counting = false;
std::atomic<long> allocations{0};
void* first_stack[32];
int first_depth = 0;

[[maybe_unused]] void* counted(std::size_t n, std::size_t align = 0) {
  if (counting) {
    counting = false;  // backtrace() may allocate on its first call
    if (allocations.fetch_add(1) == 0) first_depth = backtrace(first_stack, 32);
    counting = true;
  }
  void* p = align ? std::aligned_alloc(align, (n + align - 1) / align * align) : std::malloc(n ? n : 1);
  if (!p) throw std::bad_alloc();
  return p;
}
}  // namespace

#ifndef KICKER_ASAN
void* operator new(std::size_t n) { return counted(n); }
void* operator new[](std::size_t n) { return counted(n); }
void* operator new(std::size_t n, std::align_val_t a) { return counted(n, static_cast<std::size_t>(a)); }
void* operator new[](std::size_t n, std::align_val_t a) { return counted(n, static_cast<std::size_t>(a)); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  try { return counted(n); } catch (...) { return nullptr; }
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  try { return counted(n); } catch (...) { return nullptr; }
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
#endif

namespace kicker {
namespace {

// plays `cycles` cycles with the ball moving about the robot's half, counting
// only inside Runner::cycle()
long allocations_in_cycles(test::RunnerRig& rig, int cycles, int start) {
  allocations = 0;
  first_depth = 0;
  for (int k = start; k < start + cycles; ++k) {
    // the ball rolls back and forth in front of the defender and the attacker
    const double phase = 0.01 * k;
    rig.camera.ball = {-0.3 + 0.5 * (0.5 + 0.5 * std::sin(phase)), 0.25 * std::sin(2.7 * phase)};
    rig.camera.ball_visible = (k / 200) % 5 != 2;  // and is unseen now and then
    counting = true;
    rig.runner->cycle();
    counting = false;
    rig.between();
  }
  return allocations.load();
}

void print_first_allocation() {
  if (first_depth == 0) return;
  std::fprintf(stderr, "the first allocation inside the cycle:\n");
  backtrace_symbols_fd(first_stack, first_depth, STDERR_FILENO);
}

TEST(CycleAllocations, ThousandCyclesOfPlayWithTheRunLogAllocateNothing) {
#ifdef KICKER_ASAN
  GTEST_SKIP() << "AddressSanitizer replaces operator new: counted in the normal build";
#endif
  // the counter counts: one allocation on this thread is seen
  allocations = 0;
  counting = true;
  void* probe = ::operator new(16);  // (a direct call: not elided)
  counting = false;
  ::operator delete(probe);
  ASSERT_EQ(allocations.load(), 1);
  const auto log_file = std::filesystem::temp_directory_path() / ("kicker_cycle_alloc_" + std::to_string(::getpid()) + ".jsonl");
  {
    test::RunnerRig rig;
    RunLog log(log_file, static_cast<std::size_t>(rig.config.log_queue));
    rig.runner = std::make_unique<Runner>(rig.config, rig.model, *rig.master, rig.camera, rig.clock, rig.selector,
                                          nullptr, &log);
    rig.boot();
    // warm-up: the first decisions, episodes and safety changes size what they keep
    allocations_in_cycles(rig, 1000, 0);
    const long n = allocations_in_cycles(rig, 1000, 1000);
    if (n) print_first_allocation();
    EXPECT_EQ(n, 0) << "heap allocations in 1,000 cycles";
    std::printf("[ alloc ] %ld heap allocations in 1,000 cycles; %lld decisions, %lld transitions, %ld log lines\n", n,
                static_cast<long long>(rig.runner->stats().decisions),
                static_cast<long long>(rig.runner->stats().transitions), log.lines());
    EXPECT_GT(rig.runner->stats().decisions, 0) << "the Player never decided: the paths were not exercised";
    EXPECT_EQ(rig.runner->supervisor().state(), SafetyState::Active);
    log.flush();
    EXPECT_EQ(log.dropped(), 0u);
    EXPECT_GE(log.lines(), 2000);
  }
  std::filesystem::remove(log_file);
}

}  // namespace
}  // namespace kicker
