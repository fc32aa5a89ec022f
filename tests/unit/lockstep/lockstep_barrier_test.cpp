// The clock master's lockstep rule: required and optional peers, liveliness LOST and back, thermal lag,
// timeouts and a restarted master.
#include <gtest/gtest.h>

#include "lockstep/lockstep_barrier.hpp"

using namespace gnc::lockstep;
using Clock = LockstepBarrier::Clock;
using std::chrono::milliseconds;
using std::chrono::seconds;

namespace {

const Clock::time_point kT0{};

// The graph's peers, all alive and synced after answering tick 0.
LockstepBarrier graph(std::uint64_t thermal_lag = 0) {
  LockstepBarrier b;
  b.add_peer("actuator", PeerRole::kRequired);
  b.add_peer("thermal", PeerRole::kOptional, thermal_lag);
  b.add_peer("planner", PeerRole::kOptional);
  for (const char* p : {"actuator", "thermal", "planner"}) b.on_liveliness(p, 1, 1);
  b.published(0, kT0);
  for (const char* p : {"actuator", "thermal", "planner"}) b.on_answer(p, 0);
  return b;
}

}  // namespace

TEST(LockstepBarrier, FirstTickNeedsNothingThenEveryLivePeer) {
  LockstepBarrier b;
  b.add_peer("actuator", PeerRole::kRequired);
  b.add_peer("thermal", PeerRole::kOptional);
  EXPECT_TRUE(b.ready());
  EXPECT_EQ(b.next_tick(), 0u);
  EXPECT_EQ(b.describe_wait(), "no tick published yet");
  b.on_liveliness("thermal", 1, 1);
  b.on_answer("thermal", 0);  // synced, so from now on waited for
  b.published(0, kT0);
  EXPECT_FALSE(b.ready());
  EXPECT_EQ(b.awaited_peers(), (std::vector<std::string>{"actuator"}));  // thermal answered 0 already
  b.published(1, kT0);  // the caller moved on anyway: a timeout
  EXPECT_EQ(b.awaited_peers(), (std::vector<std::string>{"actuator", "thermal"}));
  b.on_answer("thermal", 1);
  EXPECT_FALSE(b.ready());
  b.on_answer("actuator", 1);
  EXPECT_TRUE(b.ready());
  EXPECT_EQ(b.next_tick(), 2u);
  EXPECT_EQ(b.counters().ticks_published, 2u);
  EXPECT_EQ(b.counters().timeouts, 1u);
}

TEST(LockstepBarrier, AnswersBeyondTheTickCountAndTheMaximumIsKept) {
  LockstepBarrier b = graph();
  b.published(1, kT0);
  b.on_answer("actuator", 3);
  b.on_answer("actuator", 1);  // late duplicate: does not lower the latest answered tick
  b.on_answer("thermal", 1);
  b.on_answer("planner", 1);
  EXPECT_TRUE(b.ready());
  b.published(2, kT0);
  b.on_answer("thermal", 2);
  b.on_answer("planner", 2);
  EXPECT_TRUE(b.ready());  // actuator's answer for 3 covers 2
}

TEST(LockstepBarrier, RequiredPeerIsWaitedForEvenWhenLost) {
  LockstepBarrier b = graph();
  b.on_liveliness("actuator", 0, -1);
  b.published(1, kT0);
  b.on_answer("thermal", 1);
  b.on_answer("planner", 1);
  EXPECT_FALSE(b.ready());
  EXPECT_EQ(b.awaited_peers(), (std::vector<std::string>{"actuator"}));
  EXPECT_EQ(b.counters().peers_dropped, 0u);
  EXPECT_NE(b.describe_wait().find("actuator silent (last answered 0, liveliness LOST)"), std::string::npos)
      << b.describe_wait();
}

TEST(LockstepBarrier, OnlyALostRequiredPeerHoldsTheClockWithoutTimeout) {
  LockstepBarrier b = graph();
  b.published(1, kT0);
  b.on_answer("thermal", 1);
  b.on_answer("planner", 1);
  EXPECT_FALSE(b.awaiting_lost_required_peer());  // alive but silent: the caller's timeout applies
  b.on_liveliness("actuator", 0, -1);
  EXPECT_TRUE(b.awaiting_lost_required_peer());   // LOST: its restart is awaited
  b.on_liveliness("actuator", 1, 1);
  EXPECT_FALSE(b.awaiting_lost_required_peer());
  b.on_liveliness("planner", 0, -1);               // an optional peer LOST is dropped, never held for
  EXPECT_FALSE(b.awaiting_lost_required_peer());
  b.on_liveliness("actuator", 0, -1);
  b.on_answer("actuator", 1);                      // answered before it was lost: nothing is awaited
  EXPECT_FALSE(b.awaiting_lost_required_peer());
}

TEST(LockstepBarrier, LostOptionalPeerIsDroppedAtOnce) {
  LockstepBarrier b = graph();
  b.published(1, kT0);
  b.on_answer("actuator", 1);
  b.on_answer("planner", 1);
  EXPECT_FALSE(b.ready());  // thermal alive and synced: waited for
  EXPECT_EQ(b.awaited_peers(), (std::vector<std::string>{"thermal"}));
  b.on_liveliness("thermal", 0, -1);
  EXPECT_TRUE(b.ready());  // no timeout needed
  EXPECT_EQ(b.counters().peers_dropped, 1u);
  b.published(2, kT0 + milliseconds(1));
  EXPECT_EQ(b.counters().timeouts, 0u);
  EXPECT_NE(b.describe_wait().find("thermal not waited for (liveliness LOST)"), std::string::npos) << b.describe_wait();
}

TEST(LockstepBarrier, SilentOptionalPeerCostsOneTimeoutNotOnePerTick) {
  LockstepBarrier b = graph();
  b.published(1, kT0);
  b.on_answer("actuator", 1);
  b.on_answer("planner", 1);
  EXPECT_TRUE(b.timed_out(kT0 + seconds(11), 10.0)) << "thermal alive but silent";
  b.published(2, kT0 + seconds(11));  // the clock moves on without it
  EXPECT_EQ(b.counters().timeouts, 1u);
  EXPECT_EQ(b.counters().peers_dropped, 1u);
  b.on_answer("actuator", 2);
  b.on_answer("planner", 2);
  EXPECT_TRUE(b.ready()) << "the silent thermal monitor is no longer waited for: " << b.describe_wait();
  b.published(3, kT0 + seconds(11));
  EXPECT_EQ(b.counters().timeouts, 1u);
  b.on_answer("thermal", 1);  // it speaks again: waited for from now on
  b.on_answer("actuator", 3);
  b.on_answer("planner", 3);
  EXPECT_FALSE(b.ready());
  EXPECT_EQ(b.awaited_peers(), (std::vector<std::string>{"thermal"}));
  b.on_answer("thermal", 3);
  EXPECT_TRUE(b.ready());
  EXPECT_EQ(b.counters().peers_dropped, 1u) << "a required peer is never dropped";
}

TEST(LockstepBarrier, PeerBackIsWaitedForOnlyAfterItAnsweredOnce) {
  LockstepBarrier b = graph();
  b.on_liveliness("planner", 0, -1);
  b.on_liveliness("planner", 1, 1);  // restarted: not synced yet
  b.published(1, kT0);
  b.on_answer("actuator", 1);
  b.on_answer("thermal", 1);
  EXPECT_TRUE(b.ready());
  EXPECT_NE(b.describe_wait().find("planner not waited for (re-syncing)"), std::string::npos) << b.describe_wait();
  b.published(2, kT0);
  b.on_answer("planner", 1);  // its first answer (an older tick) re-syncs it
  b.on_answer("actuator", 2);
  b.on_answer("thermal", 2);
  EXPECT_FALSE(b.ready());
  EXPECT_EQ(b.awaited_peers(), (std::vector<std::string>{"planner"}));
  b.on_answer("planner", 2);
  EXPECT_TRUE(b.ready());
}

TEST(LockstepBarrier, ThermalLagNeedsTickKMinusLag) {
  LockstepBarrier b = graph(2);
  for (std::uint64_t k = 1; k <= 5; ++k) {
    b.published(k, kT0);
    b.on_answer("actuator", k);
    b.on_answer("planner", k);
    if (k >= 3) {
      EXPECT_FALSE(b.ready()) << k;  // thermal has answered only up to k − 3
      b.on_answer("thermal", k - 2);
    }
    EXPECT_TRUE(b.ready()) << k;  // an answer for k − 2 is enough; ticks 1, 2 need only tick 0's
  }
}

TEST(LockstepBarrier, LagLargerThanTickNeedsNoAnswer) {
  LockstepBarrier b;
  b.add_peer("thermal", PeerRole::kOptional, 5);
  b.on_liveliness("thermal", 1, 1);
  b.on_answer("thermal", 0);
  for (std::uint64_t k = 0; k < 5; ++k) {
    b.published(k, kT0);
    EXPECT_TRUE(b.ready()) << k;
  }
  b.published(5, kT0);
  EXPECT_TRUE(b.ready());  // needs tick 0, answered
  b.published(6, kT0);
  EXPECT_FALSE(b.ready());  // needs tick 1
}

TEST(LockstepBarrier, TimedOutOnlyWhileWaitingAndAfterTheTimeout) {
  LockstepBarrier b = graph();
  b.published(1, kT0);
  EXPECT_FALSE(b.timed_out(kT0 + milliseconds(3000), milliseconds(3000)));  // exactly the timeout: not yet
  EXPECT_TRUE(b.timed_out(kT0 + milliseconds(3001), milliseconds(3000)));
  for (const char* p : {"actuator", "thermal", "planner"}) b.on_answer(p, 1);
  EXPECT_FALSE(b.timed_out(kT0 + milliseconds(10000), milliseconds(3000)));  // ready: nothing to time out
  b.published(2, kT0 + milliseconds(10000));
  EXPECT_FALSE(b.timed_out(kT0 + milliseconds(12000), milliseconds(3000)));  // measured from the last tick
}

TEST(LockstepBarrier, TimeoutInSecondsIsTheSameRule) {
  LockstepBarrier b = graph();
  b.published(1, kT0);
  EXPECT_FALSE(b.timed_out(kT0 + milliseconds(2999), 3.0));
  EXPECT_TRUE(b.timed_out(kT0 + milliseconds(3001), 3.0));
}

TEST(LockstepBarrier, RestartedRequiredPeerGetsTheAwaitedTickAgain) {
  LockstepBarrier b = graph();
  b.published(1, kT0);
  EXPECT_FALSE(b.resend_due());
  b.on_liveliness("actuator", 0, -1);  // killed before answering tick 1
  EXPECT_FALSE(b.resend_due());
  b.on_liveliness("actuator", 1, 1);  // restarted: resumes from tick 0, never saw tick 1
  EXPECT_TRUE(b.resend_due());
  b.resent(kT0 + milliseconds(800));
  EXPECT_FALSE(b.resend_due());
  EXPECT_EQ(b.counters().resends, 1u);
  EXPECT_FALSE(b.timed_out(kT0 + milliseconds(3500), 3.0));  // the wait restarted with the resend
  b.on_answer("actuator", 1);
  b.on_answer("thermal", 1);
  b.on_answer("planner", 1);
  EXPECT_TRUE(b.ready());
  EXPECT_FALSE(b.resend_due());
  // An optional peer's restart needs no resend (it is not waited for until it answers), nor does a required
  // peer that had already answered the tick.
  b.published(2, kT0);
  b.on_answer("actuator", 2);
  b.on_liveliness("actuator", 1, 1);
  b.on_liveliness("planner", 1, 1);
  EXPECT_FALSE(b.resend_due());
  EXPECT_THROW(LockstepBarrier().resent(kT0), std::invalid_argument);
}

TEST(LockstepBarrier, RestartedMasterResumesAfterItsLastTickNeverBackwards) {
  LockstepBarrier b;
  b.add_peer("actuator", PeerRole::kRequired);
  b.resume_after(41);
  EXPECT_EQ(b.next_tick(), 42u);
  EXPECT_TRUE(b.ready());  // tick 41's answers went to the predecessor
  EXPECT_EQ(b.describe_wait(), "tick 41: resumed, not waiting");
  EXPECT_THROW(b.published(41, kT0), std::invalid_argument);
  EXPECT_THROW(b.published(7, kT0), std::invalid_argument);
  b.published(42, kT0);
  EXPECT_EQ(b.counters().timeouts, 0u);
  EXPECT_FALSE(b.ready());
  EXPECT_THROW(b.resume_after(41), std::invalid_argument);
  b.on_answer("actuator", 42);
  EXPECT_TRUE(b.ready());
  EXPECT_EQ(b.next_tick(), 43u);
}

TEST(LockstepBarrier, BadPeerNamesAreRefused) {
  LockstepBarrier b;
  EXPECT_THROW(b.add_peer("", PeerRole::kOptional), std::invalid_argument);
  b.add_peer("actuator", PeerRole::kRequired);
  EXPECT_THROW(b.add_peer("actuator", PeerRole::kOptional), std::invalid_argument);
  EXPECT_THROW(b.on_answer("thermal", 0), std::invalid_argument);
  EXPECT_THROW(b.on_liveliness("thermal", 1, 1), std::invalid_argument);
}
