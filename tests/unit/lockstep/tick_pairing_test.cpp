// Tick pairing of two streams: order, out-of-order arrival, gaps reported, bounds.
#include <gtest/gtest.h>

#include <string>

#include "lockstep/tick_pairing.hpp"

using namespace gnc::lockstep;

namespace {

using Pairing = TickPairing<int, std::string>;

std::vector<std::uint64_t> ticks(const std::vector<Pairing::Pair>& pairs) {
  std::vector<std::uint64_t> out;
  for (const auto& p : pairs) out.push_back(p.tick);
  return out;
}

}  // namespace

TEST(TickPairing, PairsEqualTicksWithTheirPayloads) {
  Pairing p;
  EXPECT_TRUE(p.push_a(0, 100).empty());
  const auto pairs = p.push_b(0, "zero");
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0].tick, 0u);
  EXPECT_EQ(pairs[0].a, 100);
  EXPECT_EQ(pairs[0].b, "zero");
  EXPECT_EQ(pairs[0].skipped_before, 0u);
  EXPECT_EQ(p.pending_a() + p.pending_b(), 0u);
  EXPECT_EQ(p.last_paired_tick(), 0u);
}

TEST(TickPairing, OneSideAheadIsReleasedInTickOrder) {
  Pairing p;
  for (std::uint64_t k = 0; k < 5; ++k) EXPECT_TRUE(p.push_a(k, static_cast<int>(k)).empty());
  EXPECT_EQ(ticks(p.push_b(0, "0")), (std::vector<std::uint64_t>{0}));
  EXPECT_EQ(ticks(p.push_b(1, "1")), (std::vector<std::uint64_t>{1}));
  // b arrives out of order: 3 waits (a's 2 might still be paired), then 2 releases 2 and 3 together.
  EXPECT_TRUE(p.push_b(3, "3").empty());
  const auto both = p.push_b(2, "2");
  EXPECT_EQ(ticks(both), (std::vector<std::uint64_t>{2, 3}));
  EXPECT_EQ(both[1].a, 3);
  EXPECT_EQ(p.counters().ticks_skipped, 0u);
  EXPECT_EQ(p.counters().paired, 4u);
}

TEST(TickPairing, MissedTicksAreDroppedOnceTheOtherSideHasMovedOnAndReportedAsSkipped) {
  Pairing p;
  p.push_a(0, 0);
  p.push_b(0, "0");
  // Ticks 1 and 2 of side b are lost.
  p.push_a(1, 1);
  p.push_a(2, 2);
  p.push_a(3, 3);
  EXPECT_TRUE(p.push_b(3, "3").size() == 0u) << "a single later b item may still be overtaken";
  const auto pairs = p.push_b(4, "4");  // a second later item: a's 1, 2 are unpairable for good
  EXPECT_EQ(ticks(pairs), (std::vector<std::uint64_t>{3}));
  EXPECT_EQ(pairs[0].skipped_before, 2u);
  EXPECT_EQ(p.counters().ticks_skipped, 2u);
  EXPECT_EQ(p.counters().dropped_unpaired, 2u);
  EXPECT_EQ(ticks(p.push_a(4, 4)), (std::vector<std::uint64_t>{4}));
  EXPECT_EQ(p.counters().ticks_skipped, 2u);
}

TEST(TickPairing, ASingleItemFarBeyondTheHorizonReleasesTheOldOnes) {
  Pairing p({256, 10});
  p.push_a(0, 0);
  EXPECT_TRUE(p.push_b(10, "10").empty());  // 10 ahead: within the horizon, a's 0 may still pair
  EXPECT_EQ(p.pending_a(), 1u);
  p.push_a(11, 11);  // does not change a's oldest
  EXPECT_EQ(p.pending_a(), 2u);
  Pairing q({256, 10});
  q.push_a(0, 0);
  q.push_b(11, "11");  // 11 ahead: beyond the horizon
  EXPECT_EQ(q.pending_a(), 0u);
  EXPECT_EQ(q.counters().dropped_unpaired, 1u);
}

TEST(TickPairing, UnpairedItemsAreBoundedPerSideOldestDropped) {
  Pairing p({8, 1000});
  for (std::uint64_t k = 0; k < 100; ++k) p.push_a(k, static_cast<int>(k));
  EXPECT_EQ(p.pending_a(), 8u);
  EXPECT_EQ(p.counters().dropped_overflow, 92u);
  EXPECT_TRUE(p.push_b(91, "91").empty()) << "91 was dropped as one of the oldest";
  const auto pairs = p.push_b(92, "92");
  EXPECT_EQ(ticks(pairs), (std::vector<std::uint64_t>{92}));
  EXPECT_EQ(pairs[0].a, 92);
  EXPECT_THROW(Pairing({0, 10}), std::invalid_argument);
}

TEST(TickPairing, StaleAndDuplicateItemsNeverPairTwice) {
  Pairing p;
  p.push_a(5, 5);
  p.push_b(5, "5");
  EXPECT_TRUE(p.push_a(5, 55).empty());
  EXPECT_TRUE(p.push_b(4, "4").empty());
  EXPECT_EQ(p.counters().dropped_stale, 2u);
  EXPECT_EQ(p.pending_a() + p.pending_b(), 0u);
  p.push_a(6, 6);
  p.push_a(6, 66);  // a re-sent sample replaces the pending one
  const auto pairs = p.push_b(6, "6");
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0].a, 66);
}

TEST(TickPairing, ResumedConsumerReportsTheGapSinceItsLastTick) {
  Pairing p;
  p.push_a(100, 100);  // arrived before the restored state said where to resume
  p.resume_after(120);
  EXPECT_EQ(p.pending_a(), 0u);
  EXPECT_EQ(p.counters().dropped_stale, 1u);
  p.push_a(130, 130);
  const auto pairs = p.push_b(130, "130");
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0].skipped_before, 9u);  // 121 … 129 missed
}

TEST(TickPairing, MemoryStaysBoundedWhenOneSideIsSilentForever) {
  Pairing p({64, 200});
  for (std::uint64_t k = 0; k < 100000; ++k) {
    p.push_a(k, 0);
    ASSERT_LE(p.pending_a(), 64u);
  }
  EXPECT_EQ(p.counters().dropped_overflow, 100000u - 64u);
}
