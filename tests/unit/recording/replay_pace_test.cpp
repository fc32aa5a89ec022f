// Replay pacing: sim time over speed from the first message; what cannot be placed in sim time goes out at once.
#include "recording/replay_pace.hpp"

#include <gtest/gtest.h>

namespace gnc::recording {
namespace {

TEST(ReplayPace, SimTimeScaledBySpeedFromTheFirstMessage) {
  ReplayPace pace(20.0, false);
  EXPECT_DOUBLE_EQ(pace.due_wall_s(5580.0), 0.0);
  EXPECT_NEAR(pace.due_wall_s(5580.1), 0.1 / 20.0, 1e-12);  // 5580.1 - 5580 is 0.1 to ~1e-13 in binary
  EXPECT_DOUBLE_EQ(pace.due_wall_s(5640.0), 60.0 / 20.0);
  EXPECT_DOUBLE_EQ(pace.due_wall_s(5640.0), 3.0);  // the other topics of the same tick: the same instant
}

TEST(ReplayPace, UnplaceableMessagesGoOutAtOnce) {
  ReplayPace pace(1.0, false);
  pace.due_wall_s(100.0);
  pace.due_wall_s(160.0);
  EXPECT_DOUBLE_EQ(pace.due_wall_s(std::nan("")), 0.0);  // a forged stamp
  EXPECT_DOUBLE_EQ(pace.due_wall_s(150.0), 0.0);         // behind the newest: a history resent after a restart
  EXPECT_DOUBLE_EQ(pace.due_wall_s(170.0), 70.0);        // and the pace resumes from the first message
}

TEST(ReplayPace, AsFastAsPossibleIsAlwaysNow) {
  ReplayPace pace(1.0, true);
  EXPECT_DOUBLE_EQ(pace.due_wall_s(0.0), 0.0);
  EXPECT_DOUBLE_EQ(pace.due_wall_s(1e6), 0.0);
}

}  // namespace
}  // namespace gnc::recording
