#pragma once
// Local-vertical local-horizontal frame (docs/design.md §4):
//   z_L = −r̂ (nadir), y_L = −(r × v)/|r × v| (negative orbit normal), x_L = y_L × z_L (≈ velocity).
#include "math/rotation.hpp"

namespace gnc::frames {

using math::Mat3;
using math::Quat;
using math::Vec3;

// R_L_I: rows are the LVLH axes in ECI components, so v_L = R_L_I v_I. Throws std::invalid_argument when
// r and v are (nearly) parallel or zero.
Mat3 dcm_L_I(const Vec3& r_I, const Vec3& v_I);
Quat q_L_I_from_rv(const Vec3& r_I, const Vec3& v_I);

// Angular velocity of LVLH relative to ECI, in LVLH components, for a circular orbit: −n ŷ_L
// (the frame turns once per orbit about the orbit normal, which is −y_L).
Vec3 lvlh_rate_L(const Vec3& r_I, const Vec3& v_I);

}  // namespace gnc::frames
