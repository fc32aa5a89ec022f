#include "frames/lvlh.hpp"

#include <stdexcept>

namespace gnc::frames {

Mat3 dcm_L_I(const Vec3& r_I, const Vec3& v_I) {
  const Vec3 h = r_I.cross(v_I);
  const double r_norm = r_I.norm();
  if (!(r_norm > 0.0) || !(h.norm() > 1e-9 * r_norm * v_I.norm()))
    throw std::invalid_argument("LVLH undefined: position and velocity are zero or parallel");
  const Vec3 z_L = -r_I / r_norm;
  const Vec3 y_L = -h.normalized();
  const Vec3 x_L = y_L.cross(z_L);
  Mat3 R_L_I;
  R_L_I.row(0) = x_L.transpose();
  R_L_I.row(1) = y_L.transpose();
  R_L_I.row(2) = z_L.transpose();
  return R_L_I;
}

Quat q_L_I_from_rv(const Vec3& r_I, const Vec3& v_I) { return math::quat_from_dcm(dcm_L_I(r_I, v_I)); }

Vec3 lvlh_rate_L(const Vec3& r_I, const Vec3& v_I) {
  // ω = (r × v)/|r|² for the rotation of r̂; in LVLH components the orbit normal is −y_L.
  const Vec3 w_I = r_I.cross(v_I) / r_I.squaredNorm();
  return dcm_L_I(r_I, v_I) * w_I;
}

}  // namespace gnc::frames
