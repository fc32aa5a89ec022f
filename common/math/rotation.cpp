#include "math/rotation.hpp"

#include <algorithm>
#include <cmath>

namespace gnc::math {

double wrap_two_pi(double angle_rad) {
  double wrapped = std::fmod(angle_rad, kTwoPi);
  if (wrapped < 0.0) wrapped += kTwoPi;
  return wrapped >= kTwoPi ? 0.0 : wrapped;
}

double wrap_pi(double angle_rad) {
  double wrapped = wrap_two_pi(angle_rad);
  return wrapped > kPi ? wrapped - kTwoPi : wrapped;
}

Mat3 frame_rotation_x(double angle_rad) {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  Mat3 R;
  R << 1, 0, 0, 0, c, s, 0, -s, c;
  return R;
}

Mat3 frame_rotation_y(double angle_rad) {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  Mat3 R;
  R << c, 0, -s, 0, 1, 0, s, 0, c;
  return R;
}

Mat3 frame_rotation_z(double angle_rad) {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  Mat3 R;
  R << c, s, 0, -s, c, 0, 0, 0, 1;
  return R;
}

Quat canonical(const Quat& q) {
  Quat n = q.normalized();
  if (n.w() < 0.0) n.coeffs() *= -1.0;
  return n;
}

Quat quat_from_dcm(const Mat3& R_B_A) { return canonical(Quat(R_B_A)); }

double attitude_error_rad(const Quat& q_a, const Quat& q_b) {
  // 2·atan2(|vec|, |w|) of the relative quaternion is accurate near zero, unlike 2·acos(q_a·q_b).
  const Quat rel = q_a.normalized().conjugate() * q_b.normalized();
  return 2.0 * std::atan2(rel.vec().norm(), std::abs(rel.w()));
}

double angle_between_rad(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

Mat3 skew(const Vec3& a) {
  Mat3 S;
  S << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return S;
}

Eigen::Vector4d quat_derivative_wxyz(const Quat& q_B_I, const Vec3& w_B) {
  const Quat omega(0.0, w_B.x(), w_B.y(), w_B.z());
  const Quat prod = omega * q_B_I;
  return Eigen::Vector4d(-0.5 * prod.w(), -0.5 * prod.x(), -0.5 * prod.y(), -0.5 * prod.z());
}

Quat propagate_constant_rate(const Quat& q_B_I, const Vec3& w_B, double dt_s) {
  const double angle = w_B.norm() * dt_s;
  if (angle == 0.0) return q_B_I;
  // R_B_I(t+dt) = R_delta R_B_I(t), with R_delta the frame rotation by `angle` about w_B (body frame moves
  // forward about w_B, so components rotate backwards).
  const Quat delta(Eigen::AngleAxisd(-angle, w_B.normalized()));
  return (delta * q_B_I).normalized();
}

Vec3 rotation_vector(const Quat& q_from, const Quat& q_to) {
  Quat rel = (q_to * q_from.conjugate()).normalized();
  if (rel.w() < 0.0) rel.coeffs() *= -1.0;
  const double s = rel.vec().norm();
  if (s < 1e-15) return 2.0 * rel.vec();
  const double angle = 2.0 * std::atan2(s, rel.w());
  return rel.vec() / s * angle;
}

bool is_unit_quaternion(double w, double x, double y, double z, double tolerance) {
  if (!std::isfinite(w) || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) return false;
  return std::abs(std::sqrt(w * w + x * x + y * y + z * z) - 1.0) <= tolerance;
}

}  // namespace gnc::math
