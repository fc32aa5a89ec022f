#include <gtest/gtest.h>

#include "frames/attitude_arg.hpp"

using namespace gnc;

TEST(AttitudeArg, NamedAttitudes) {
  EXPECT_EQ(frames::parse_attitude("+XVV").text, "+XVV");
  EXPECT_LT(math::attitude_error_rad(frames::parse_attitude("+XVV").q_B_L(), math::Quat::Identity()), 1e-15);
  const auto minus = frames::parse_attitude("-XVV");
  EXPECT_NEAR(math::rad_to_deg(math::attitude_error_rad(minus.q_B_L(), math::Quat::Identity())), 180.0, 1e-9);
}

TEST(AttitudeArg, YawPitchRoll) {
  const auto t = frames::parse_attitude("ypr:10,-5.5,+3");
  EXPECT_DOUBLE_EQ(t.ypr.yaw_deg, 10.0);
  EXPECT_DOUBLE_EQ(t.ypr.pitch_deg, -5.5);
  EXPECT_DOUBLE_EQ(t.ypr.roll_deg, 3.0);
  // A pitch beyond 90° is the same attitude as its 3-2-1 twin.
  EXPECT_LT(math::attitude_error_rad(frames::parse_attitude("ypr:0,160,0").q_B_L(),
                                     frames::parse_attitude("ypr:180,20,180").q_B_L()), 1e-12);
}

TEST(AttitudeArg, RejectsEverythingElse) {
  for (const char* bad : {"", "XVV+", "+xvv", "ypr:", "ypr:1,2", "ypr:1,2,3,4", "ypr:a,2,3", "ypr:1,,3", "ypr:nan,0,0",
                          "ypr:inf,0,0", "ypr:200,0,0", "ypr:0,0,-181", "ypr:1e400,0,0", "ypr:1 2,0,0", "eigen"}) {
    EXPECT_THROW(frames::parse_attitude(bad), std::invalid_argument) << bad;
  }
  try {
    frames::parse_attitude("ypr:1,x,3");
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("pitch"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("ypr:1,x,3"), std::string::npos);
  }
}
