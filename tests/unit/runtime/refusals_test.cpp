// Refusal counting: every refusal counted by topic and reason, a log line only at the 1st, 10th, 100th, ...
#include "runtime/refusals.hpp"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

namespace {

TEST(RefusalCounts, CountsByTopicAndReasonAndLogsAtPowersOfTen) {
  gnc::runtime::RefusalCounts counts;
  int logged = 0;
  for (int i = 0; i < 1000; ++i) logged += counts.count("ephemeris/state", "time not finite");
  EXPECT_EQ(logged, 4) << "1st, 10th, 100th and 1000th";
  for (int i = 0; i < 20; ++i) counts.count("attitude/command", "quaternion not unit");
  EXPECT_EQ(counts.total(), 1020u);
  const auto rows = counts.by_reason();
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].topic, "ephemeris/state");
  EXPECT_EQ(rows[0].count, 1000u);
  EXPECT_EQ(rows[1].reason, "quaternion not unit");
  EXPECT_EQ(rows[1].count, 20u);
}

TEST(RefusalCounts, ConcurrentCountersLoseNothing) {
  gnc::runtime::RefusalCounts counts;
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&counts, t] {
      for (int i = 0; i < 5000; ++i) counts.count(t % 2 ? "attitude/state" : "thermal/status", "tick went backwards");
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(counts.total(), 20000u);
  std::uint64_t sum = 0;
  for (const auto& r : counts.by_reason()) sum += r.count;
  EXPECT_EQ(sum, 20000u);
}

}  // namespace
