// Refusal counting: every refusal counted by topic and reason, a log line only at the 1st, 10th, 100th, ...
#include "runtime/refusals.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <string>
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

// More (topic, reason) pairs than a health sample carries: each topic's total must survive the cut, exactly.
TEST(FitRefusals, FoldsTheRareReasonsPerTopicKeepingEveryTopicTotal) {
  std::vector<gnc::runtime::RefusalCount> rows;
  std::map<std::string, std::uint64_t> totals;
  const std::vector<std::string> topics{"ephemeris/state", "attitude/state", "attitude/command", "thermal/status", "plan/maneuver"};
  std::uint64_t n = 100000;
  for (int reason = 0; reason < 10; ++reason)
    for (const auto& topic : topics) {
      rows.push_back({topic, "reason " + std::to_string(reason), n});
      totals[topic] += n--;
    }
  ASSERT_EQ(rows.size(), 50u);
  const auto fitted = gnc::runtime::fit_refusals(rows, 32);
  EXPECT_LE(fitted.size(), 32u);
  std::map<std::string, std::uint64_t> got;
  for (const auto& r : fitted) got[r.topic] += r.count;
  EXPECT_EQ(got, totals);
  // The most frequent pairs come through as they are.
  EXPECT_EQ(fitted.front().topic, rows.front().topic);
  EXPECT_EQ(fitted.front().reason, rows.front().reason);
  EXPECT_EQ(std::count_if(fitted.begin(), fitted.end(), [](const auto& r) { return r.reason == "other reasons"; }), 5);
  // Within the bound nothing is folded.
  rows.resize(20);
  const auto small = gnc::runtime::fit_refusals(rows, 32);
  ASSERT_EQ(small.size(), 20u);
  EXPECT_EQ(small.back().reason, rows.back().reason);
}

}  // namespace
