#include <gtest/gtest.h>

#include <random>

#include "math/rotation.hpp"

using namespace gnc::math;

namespace {
Quat random_quat(std::mt19937& rng) {
  std::normal_distribution<double> g;
  return Quat(g(rng), g(rng), g(rng), g(rng)).normalized();
}
}  // namespace

TEST(FrameRotation, MapsComponentsIntoRotatedFrame) {
  // A frame rotated +90° about z: the old x axis has components (0, −1, 0) in the new frame.
  const Vec3 v = frame_rotation_z(kPi / 2) * Vec3::UnitX();
  EXPECT_NEAR(v.x(), 0.0, 1e-15);
  EXPECT_NEAR(v.y(), -1.0, 1e-15);
  // About y: old z axis → (−1, 0, 0)... x_new = cos·x − sin·z, so z maps to −sin = −1 in x.
  const Vec3 w = frame_rotation_y(kPi / 2) * Vec3::UnitZ();
  EXPECT_NEAR(w.x(), -1.0, 1e-15);
  const Vec3 u = frame_rotation_x(kPi / 2) * Vec3::UnitY();
  EXPECT_NEAR(u.z(), -1.0, 1e-15);
}

TEST(Quaternion, DcmRoundTripAndComposition) {
  std::mt19937 rng(7);
  for (int i = 0; i < 200; ++i) {
    const Quat q_B_L = random_quat(rng), q_L_I = random_quat(rng);
    const Mat3 R_B_I = q_B_L.toRotationMatrix() * q_L_I.toRotationMatrix();
    const Quat q_B_I = quat_from_dcm(R_B_I);
    EXPECT_GE(q_B_I.w(), 0.0);
    EXPECT_LT(attitude_error_rad(q_B_I, q_B_L * q_L_I), 1e-12);
    EXPECT_TRUE((q_B_I.toRotationMatrix() - R_B_I).isZero(1e-12));
  }
}

TEST(Quaternion, ConstantRatePropagationMatchesIntegratedKinematics) {
  // Independent check: RK4 on dq/dt = −½ (0, w) ⊗ q against the closed-form exponential.
  const Quat q0 = Quat(0.3, -0.2, 0.9, 0.1).normalized();
  const Vec3 w(0.01, -0.02, 0.015);
  const double T = 100.0, h = 0.01;
  Eigen::Vector4d y(q0.w(), q0.x(), q0.y(), q0.z());
  const auto f = [&](const Eigen::Vector4d& s) { return quat_derivative_wxyz(Quat(s(0), s(1), s(2), s(3)), w); };
  for (int k = 0; k < static_cast<int>(T / h); ++k) {
    const auto k1 = f(y), k2 = f(y + 0.5 * h * k1), k3 = f(y + 0.5 * h * k2), k4 = f(y + h * k3);
    y += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  const Quat q_rk4(y(0), y(1), y(2), y(3));
  EXPECT_LT(attitude_error_rad(q_rk4.normalized(), propagate_constant_rate(q0, w, T)), 1e-9);
  // The body turned by |w| T about w: the body-frame image of an inertial vector along w is unchanged.
  const Vec3 along_w_I = q0.conjugate() * w.normalized();
  EXPECT_TRUE((propagate_constant_rate(q0, w, T) * along_w_I - w.normalized()).isZero(1e-12));
}

TEST(Quaternion, RotationVectorInvertsExponential) {
  std::mt19937 rng(11);
  for (int i = 0; i < 100; ++i) {
    const Quat a = random_quat(rng), b = random_quat(rng);
    const Vec3 phi = rotation_vector(a, b);
    EXPECT_LE(phi.norm(), kPi + 1e-12);
    const Quat rebuilt = Quat(Eigen::AngleAxisd(phi.norm(), phi.normalized())) * a;
    EXPECT_LT(attitude_error_rad(rebuilt, b), 1e-10);
    EXPECT_NEAR(phi.norm(), attitude_error_rad(a, b), 1e-10);
  }
}

TEST(Angles, WrapAndAngleBetween) {
  EXPECT_NEAR(wrap_two_pi(-0.5), kTwoPi - 0.5, 1e-15);
  EXPECT_NEAR(wrap_pi(3 * kPi / 2), -kPi / 2, 1e-15);
  EXPECT_NEAR(angle_between_rad(Vec3(1, 0, 0), Vec3(1, 1e-9, 0)), 1e-9, 1e-20);
  EXPECT_NEAR(angle_between_rad(Vec3(1, 0, 0), Vec3(-1, 1e-9, 0)), kPi - 1e-9, 1e-15);
  EXPECT_TRUE(is_unit_quaternion(1, 0, 0, 0));
  EXPECT_FALSE(is_unit_quaternion(1, 0.1, 0, 0));
  EXPECT_FALSE(is_unit_quaternion(std::nan(""), 0, 0, 0));
}
