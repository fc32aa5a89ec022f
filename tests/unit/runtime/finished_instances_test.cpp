// Finished keyed instances are retained newest-first up to the bound; the evicted ones come out oldest first, once.
#include "runtime/finished_instances.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace gnc::runtime {
namespace {

TEST(FinishedInstances, EvictsTheOldestBeyondRetentionExactlyOnce) {
  FinishedInstances f(3);
  std::vector<std::string> evicted;
  for (int i = 0; i < 10; ++i)
    for (auto& k : f.finish(std::string("c") + std::to_string(i))) evicted.push_back(k);
  ASSERT_EQ(evicted.size(), 7u);  // 10 finished, 3 retained
  for (int i = 0; i < 7; ++i) EXPECT_EQ(evicted[static_cast<std::size_t>(i)], std::string("c") + std::to_string(i));
  EXPECT_EQ(f.size(), 3u);
}

TEST(FinishedInstances, FinishingTwiceDoesNotCountTwice) {
  FinishedInstances f(2);
  EXPECT_TRUE(f.finish("a").empty());
  EXPECT_TRUE(f.finish("a").empty());  // e.g. a repeated terminal ack
  EXPECT_TRUE(f.finish("b").empty());
  const auto out = f.finish("c");
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0], "a");
}

TEST(FinishedInstances, ReopenedKeyIsNeverEvicted) {
  FinishedInstances f(1);
  EXPECT_TRUE(f.finish("a").empty());
  f.reopen("a");
  EXPECT_EQ(f.size(), 0u);
  EXPECT_TRUE(f.finish("b").empty());  // "a" is in progress again: nothing to unregister
  f.reopen("never-finished");          // no effect
  EXPECT_EQ(f.size(), 1u);
}

}  // namespace
}  // namespace gnc::runtime
