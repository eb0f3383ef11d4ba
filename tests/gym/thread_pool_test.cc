// ThreadPool: every index runs exactly once per run, the caller works too,
// errors come back to the caller, and the pool is reusable run after run.
#include <gtest/gtest.h>

#include <atomic>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include "kicker/env/gym/vector_env.h"

namespace kicker {
namespace {

TEST(ThreadPool, RunsEveryIndexExactlyOnce) {
  for (int threads : {1, 2, 3, 8}) {
    ThreadPool pool(threads);
    EXPECT_EQ(pool.threads(), threads);
    for (int n : {0, 1, 2, 5, 100}) {
      std::vector<std::atomic<int>> runs(static_cast<std::size_t>(n));
      pool.run(n, [&](int i) { ++runs[static_cast<std::size_t>(i)]; });
      for (int i = 0; i < n; ++i) EXPECT_EQ(runs[static_cast<std::size_t>(i)], 1) << threads << " threads, n " << n;
    }
  }
}

TEST(ThreadPool, OneThreadMeansTheCallerRunsEveryJobInOrder) {
  ThreadPool pool(1);
  std::vector<int> order;
  const std::thread::id caller = std::this_thread::get_id();
  pool.run(4, [&](int i) {
    EXPECT_EQ(std::this_thread::get_id(), caller);
    order.push_back(i);
  });
  EXPECT_EQ(order, (std::vector<int>{0, 1, 2, 3}));
}

TEST(ThreadPool, TheCallerTakesJobsBesideTheWorkers) {
  // jobs that wait for each other can only finish if two threads run them
  // at once: with two threads in all, one of them is the caller
  ThreadPool pool(2);
  std::atomic<int> arrived{0};
  std::set<std::thread::id> ran;
  std::mutex m;
  pool.run(2, [&](int) {
    ++arrived;
    while (arrived < 2) std::this_thread::yield();
    std::lock_guard<std::mutex> lock(m);
    ran.insert(std::this_thread::get_id());
  });
  EXPECT_EQ(ran.size(), 2u);
  EXPECT_TRUE(ran.count(std::this_thread::get_id()));
}

TEST(ThreadPool, AJobsErrorIsRethrownAndThePoolStaysUsable) {
  ThreadPool pool(2);
  EXPECT_THROW(pool.run(10,
                        [](int i) {
                          if (i == 3) throw std::runtime_error("job 3 failed");
                        }),
               std::runtime_error);
  std::atomic<int> sum{0};
  for (int round = 0; round < 1000; ++round) pool.run(3, [&](int i) { sum += i; });
  EXPECT_EQ(sum, 3000);
}

}  // namespace
}  // namespace kicker
