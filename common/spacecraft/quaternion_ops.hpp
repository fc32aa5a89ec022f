#pragma once
// Quaternion kinematics on (w, x, y, z) 4-vectors, templated on the scalar (docs/design.md §4 convention: q_B_I's
// rotation matrix R_B_I maps ECI components to body components; composition follows the matrices).
#include <cmath>

#include "math/rotation.hpp"
#include "spacecraft/scalar_types.hpp"

namespace gnc::spacecraft {

inline QuatWxyzT<double> to_wxyz(const math::Quat& q) { return {q.w(), q.x(), q.y(), q.z()}; }
inline math::Quat to_quat(const QuatWxyzT<double>& q) { return math::Quat(q(0), q(1), q(2), q(3)); }

// R_B_I · v_I for the attitude q = q_B_I. Homogeneous in q (uses R(q) = I + 2/|q|² (w[u×] + [u×]²), u the
// vector part), so a collocation iterate whose norm drifts from 1 still rotates rigidly.
template <class T, class U>
Vec3T<T> rotate_to_body(const QuatWxyzT<T>& q_B_I, const Vec3T<U>& v_I) {
  const Vec3T<T> u = q_B_I.template tail<3>();
  const Vec3T<T> v = v_I.template cast<T>();
  const T scale = T(2.0) / q_B_I.squaredNorm();
  const Vec3T<T> uxv = u.cross(v);
  return v + scale * (q_B_I(0) * uxv + u.cross(uxv));
}

// dq_B_I/dt = −½ (0, w_B) ⊗ q_B_I (math/rotation.hpp quat_derivative_wxyz, templated):
// (0, w) ⊗ (q0, u) = (−w·u, q0 w + w × u).
template <class T>
QuatWxyzT<T> quat_derivative(const QuatWxyzT<T>& q_B_I, const Vec3T<T>& w_B) {
  const Vec3T<T> u = q_B_I.template tail<3>();
  QuatWxyzT<T> dq;
  dq(0) = T(0.5) * w_B.dot(u);
  dq.template tail<3>() = T(-0.5) * (q_B_I(0) * w_B + w_B.cross(u));
  return dq;
}

}  // namespace gnc::spacecraft
