#include <gtest/gtest.h>

#include <random>

#include "frames/euler.hpp"

using namespace gnc;
using math::Vec3;

TEST(Euler321, YawOf180IsMinusXvv) {
  const math::Mat3 R_B_L = frames::dcm_B_L_from_ypr({180.0, 0.0, 0.0});
  // Body +x points along LVLH −x, body z stays nadir.
  EXPECT_TRUE((R_B_L.transpose() * Vec3::UnitX() - (-Vec3::UnitX())).isZero(1e-12));
  EXPECT_TRUE((R_B_L.transpose() * Vec3::UnitZ() - Vec3::UnitZ()).isZero(1e-12));
}

TEST(Euler321, SequenceIsYawThenPitchThenRoll) {
  // Pitch alone by +θ about y: body x tilts toward LVLH −z (nose up) — the frame rotation convention.
  const math::Mat3 R = frames::dcm_B_L_from_ypr({0.0, 30.0, 0.0});
  const Vec3 x_B_in_L = R.transpose() * Vec3::UnitX();
  EXPECT_NEAR(x_B_in_L.z(), -0.5, 1e-12);
  // Composite equals the product of elementary rotations in 3-2-1 order.
  const math::Mat3 expected = math::frame_rotation_x(math::deg_to_rad(-20)) * math::frame_rotation_y(math::deg_to_rad(10)) *
                              math::frame_rotation_z(math::deg_to_rad(45));
  EXPECT_TRUE((frames::dcm_B_L_from_ypr({45, 10, -20}) - expected).isZero(1e-12));
}

TEST(Euler321, RoundTripAwayFromGimbalLock) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> yaw(-179.9, 179.9), pitch(-89.0, 89.0);
  for (int i = 0; i < 500; ++i) {
    const frames::YawPitchRollDeg in{yaw(rng), pitch(rng), yaw(rng)};
    const auto out = frames::ypr_from_q_B_L(frames::q_B_L_from_ypr(in));
    EXPECT_NEAR(out.yaw_deg, in.yaw_deg, 1e-8);
    EXPECT_NEAR(out.pitch_deg, in.pitch_deg, 1e-8);
    EXPECT_NEAR(out.roll_deg, in.roll_deg, 1e-8);
  }
}

TEST(Euler321, GimbalLockStillReproducesAttitude) {
  for (double pitch : {90.0, -90.0}) {
    const auto q = frames::q_B_L_from_ypr({30.0, pitch, 20.0});
    const auto out = frames::ypr_from_q_B_L(q);
    EXPECT_NEAR(out.pitch_deg, pitch, 1e-6);
    EXPECT_LT(math::attitude_error_rad(frames::q_B_L_from_ypr(out), q), 1e-6);
  }
}
