#include <gtest/gtest.h>

#include "frames/lvlh.hpp"

using namespace gnc;
using math::Vec3;

TEST(Lvlh, AxesFromPositionAndVelocity) {
  const Vec3 r(7.0e6, 1.0e5, -2.0e5), v(-50.0, 7500.0, 1200.0);
  const math::Mat3 R_L_I = frames::dcm_L_I(r, v);
  EXPECT_TRUE((R_L_I * R_L_I.transpose()).isIdentity(1e-12));
  EXPECT_NEAR(R_L_I.determinant(), 1.0, 1e-12);
  // z_L is nadir, y_L the negative orbit normal, x_L completes the triad near the velocity.
  EXPECT_TRUE((R_L_I * (-r.normalized()) - Vec3::UnitZ()).isZero(1e-12));
  EXPECT_TRUE((R_L_I * (-r.cross(v).normalized()) - Vec3::UnitY()).isZero(1e-12));
  EXPECT_GT((R_L_I * v.normalized()).x(), 0.99);
  const math::Quat q_L_I = frames::q_L_I_from_rv(r, v);
  EXPECT_TRUE((q_L_I.toRotationMatrix() - R_L_I).isZero(1e-12));
}

TEST(Lvlh, RateIsMinusMeanMotionAboutY) {
  const double a = 6.793e6, mu = 3.986004418e14, n = std::sqrt(mu / (a * a * a));
  const Vec3 r(a, 0, 0), v(0, n * a * std::cos(0.9), n * a * std::sin(0.9));
  const Vec3 w_L = frames::lvlh_rate_L(r, v);
  EXPECT_NEAR(w_L.x(), 0.0, 1e-15);
  EXPECT_NEAR(w_L.y(), -n, 1e-15);
  EXPECT_NEAR(w_L.z(), 0.0, 1e-15);
}

TEST(Lvlh, RejectsDegenerateState) {
  EXPECT_THROW(frames::dcm_L_I(Vec3(7e6, 0, 0), Vec3(10, 0, 0)), std::invalid_argument);
  EXPECT_THROW(frames::dcm_L_I(Vec3::Zero(), Vec3(0, 7e3, 0)), std::invalid_argument);
}
