// Bounded command de-duplication: FIFO eviction, the bound, the round trip.
#include <gtest/gtest.h>

#include "persist/command_dedupe.hpp"

using namespace gnc::persist;

namespace {

std::string id(int n) { return "cmd-" + std::to_string(n); }

}  // namespace

TEST(CommandDedupe, FirstTimeOnlyOnce) {
  CommandDedupe d;
  EXPECT_EQ(d.capacity(), 10000u);
  EXPECT_TRUE(d.first_time("a"));
  EXPECT_FALSE(d.first_time("a"));
  EXPECT_TRUE(d.contains("a"));
  EXPECT_FALSE(d.contains("b"));
  EXPECT_EQ(d.size(), 1u);
  EXPECT_THROW(CommandDedupe(0), std::invalid_argument);
}

TEST(CommandDedupe, OldestIdIsEvictedFirst) {
  CommandDedupe d(3);
  for (int n = 0; n < 3; ++n) d.first_time(id(n));
  EXPECT_FALSE(d.first_time(id(0)));  // a resend does not refresh an id's age
  EXPECT_TRUE(d.first_time(id(3)));   // evicts 0, the oldest
  EXPECT_FALSE(d.contains(id(0)));
  EXPECT_TRUE(d.contains(id(1)) && d.contains(id(2)) && d.contains(id(3)));
  EXPECT_TRUE(d.first_time(id(4)));  // evicts 1
  EXPECT_FALSE(d.contains(id(1)));
  EXPECT_EQ(d.size(), 3u);
  EXPECT_TRUE(d.first_time(id(0)));  // forgotten, so accepted again: the bound's price
}

TEST(CommandDedupe, BoundHoldsOverManyIds) {
  CommandDedupe d(1000);
  for (int n = 0; n < 200000; ++n) {
    ASSERT_TRUE(d.first_time(id(n)));
    ASSERT_LE(d.size(), 1000u);
  }
  EXPECT_EQ(d.size(), 1000u);
  EXPECT_TRUE(d.contains(id(199000)));
  EXPECT_FALSE(d.contains(id(198999)));
}

TEST(CommandDedupe, ResendOfTheLastCapacityIdsIsNeverReaccepted) {
  CommandDedupe d;
  for (int n = 0; n < 25000; ++n) ASSERT_TRUE(d.first_time(id(n)));
  // The most recent 10 000 (15 000 … 24 999), resent newest first and oldest first: none accepted, none evicted.
  for (int n = 24999; n >= 15000; --n) ASSERT_FALSE(d.first_time(id(n))) << n;
  for (int n = 15000; n < 25000; ++n) ASSERT_FALSE(d.first_time(id(n))) << n;
  EXPECT_EQ(d.size(), 10000u);
  EXPECT_TRUE(d.first_time(id(14999)));  // older than the window: forgotten
}

TEST(CommandDedupe, JsonRoundTripKeepsTheSetAndTheEvictionOrder) {
  CommandDedupe d(4);
  for (int n : {7, 3, 9, 1}) d.first_time(id(n));
  const nlohmann::json j = d.to_json();
  EXPECT_EQ(j.at("ids"), (nlohmann::json{"cmd-7", "cmd-3", "cmd-9", "cmd-1"}));
  CommandDedupe r = CommandDedupe::from_json(nlohmann::json::parse(j.dump()));
  EXPECT_EQ(r.capacity(), 4u);
  EXPECT_EQ(r.size(), 4u);
  for (int n : {7, 3, 9, 1}) EXPECT_FALSE(r.first_time(id(n)));
  // Same eviction order as the original: 7 goes first, then 3.
  r.first_time(id(100));
  d.first_time(id(100));
  EXPECT_FALSE(r.contains(id(7)));
  EXPECT_TRUE(r.contains(id(3)));
  EXPECT_EQ(r.to_json(), d.to_json());
}

TEST(CommandDedupe, MalformedJsonIsRefused) {
  using nlohmann::json;
  EXPECT_THROW(CommandDedupe::from_json(json::array()), std::invalid_argument);
  EXPECT_THROW(CommandDedupe::from_json(json{{"ids", json::array()}}), std::invalid_argument);
  EXPECT_THROW(CommandDedupe::from_json(json{{"capacity", 0}, {"ids", json::array()}}), std::invalid_argument);
  EXPECT_THROW(CommandDedupe::from_json(json{{"capacity", -3}, {"ids", json::array()}}), std::invalid_argument);
  EXPECT_THROW(CommandDedupe::from_json(json{{"capacity", 2}, {"ids", "a"}}), std::invalid_argument);
  EXPECT_THROW(CommandDedupe::from_json(json{{"capacity", 2}, {"ids", {"a", 1}}}), std::invalid_argument);
  EXPECT_THROW(CommandDedupe::from_json(json{{"capacity", 2}, {"ids", {"a", "a"}}}), std::invalid_argument);
  EXPECT_THROW(CommandDedupe::from_json(json{{"capacity", 2}, {"ids", {"a", "b", "c"}}}), std::invalid_argument);
}
