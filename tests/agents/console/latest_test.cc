// Latest<T>: the loop publishes without ever waiting for a reader.
#include "kicker/agents/console/latest.h"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

namespace kicker {
namespace {

struct Value {
  int a = 0, b = 0;
};

TEST(Latest, AReaderGetsTheNewestValueAndItsVersion) {
  Latest<Value> l;
  Value v;
  EXPECT_EQ(l.read(v), 0u);
  EXPECT_TRUE(l.publish({1, 2}));
  EXPECT_TRUE(l.publish({3, 4}));
  EXPECT_EQ(l.read(v), 2u);
  EXPECT_EQ(v.a, 3);
  EXPECT_EQ(v.b, 4);
}

TEST(Latest, PublishSkipsRatherThanWaitsWhileAReaderHoldsIt) {
  Latest<Value> l;
  // readers hammering the value: every publish returns at once, published or skipped
  std::atomic<bool> done{false};
  std::thread reader([&] {
    Value v;
    while (!done) {
      l.read(v);
      EXPECT_EQ(v.b, 2 * v.a);  // never torn
    }
  });
  int published = 0;
  for (int i = 1; i <= 200000; ++i) published += l.publish({i, 2 * i});
  done = true;
  reader.join();
  // how many got through depends on the scheduler (on a loaded machine the
  // reader can hold the lock at every one); none was lost or counted twice
  EXPECT_EQ(static_cast<std::uint64_t>(published) + l.skipped(), 200000u);
  EXPECT_EQ(l.version(), static_cast<std::uint64_t>(published));
  // with no reader holding it, a publish goes through
  EXPECT_TRUE(l.publish({7, 14}));
  Value v;
  EXPECT_EQ(l.read(v), static_cast<std::uint64_t>(published) + 1);
  EXPECT_EQ(v.a, 7);
}

}  // namespace
}  // namespace kicker
