// The logic thread's queue is bounded: a flood from a DDS callback is refused and counted, never buffered
// without limit, and what was accepted runs in order.
#include "runtime/event_queue.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace gnc::runtime {
namespace {

TEST(EventQueue, RefusesBeyondCapacityAndCountsEveryRefusal) {
  EventQueue q(16);
  std::vector<int> ran;
  int accepted = 0;
  for (int i = 0; i < 1000; ++i) accepted += q.post([&ran, i] { ran.push_back(i); }) ? 1 : 0;
  EXPECT_EQ(accepted, 16);
  EXPECT_EQ(q.dropped(), 1000u - 16u);
  EXPECT_EQ(q.run_for(std::chrono::milliseconds(0)), 16u);
  ASSERT_EQ(ran.size(), 16u);
  for (int i = 0; i < 16; ++i) EXPECT_EQ(ran[static_cast<std::size_t>(i)], i);  // the first ones, in order
  EXPECT_TRUE(q.post([] {}));  // room again once drained
}

TEST(EventQueue, WakeEndsTheWaitWithoutQueueingWork) {
  EventQueue q(1);
  ASSERT_TRUE(q.post([] {}));
  q.wake();  // never refused, even when full
  EXPECT_EQ(q.run_for(std::chrono::milliseconds(0)), 1u);
  q.wake();
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(q.run_for(std::chrono::seconds(5)), 0u);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(4));
  EXPECT_EQ(q.dropped(), 0u);
}

TEST(EventQueue, AtMostMaxItemsRunOldestFirstTheRestStayQueued) {
  EventQueue q(64);
  std::vector<int> ran;
  for (int i = 0; i < 50; ++i) ASSERT_TRUE(q.post([&ran, i] { ran.push_back(i); }));
  EXPECT_EQ(q.run_for(std::chrono::milliseconds(0), 20), 20u);
  EXPECT_EQ(q.run_for(std::chrono::milliseconds(0), 20), 20u);
  EXPECT_EQ(q.run_for(std::chrono::milliseconds(0), 20), 10u);
  ASSERT_EQ(ran.size(), 50u);
  for (int i = 0; i < 50; ++i) EXPECT_EQ(ran[static_cast<std::size_t>(i)], i);  // every one, once, in order
  EXPECT_EQ(q.dropped(), 0u);
}

}  // namespace
}  // namespace gnc::runtime
