#include "frames/euler.hpp"

#include <algorithm>
#include <cmath>

namespace gnc::frames {

using math::deg_to_rad;
using math::rad_to_deg;

math::Mat3 dcm_B_L_from_ypr(const YawPitchRollDeg& ypr) {
  return math::frame_rotation_x(deg_to_rad(ypr.roll_deg)) * math::frame_rotation_y(deg_to_rad(ypr.pitch_deg)) *
         math::frame_rotation_z(deg_to_rad(ypr.yaw_deg));
}

math::Quat q_B_L_from_ypr(const YawPitchRollDeg& ypr) { return math::quat_from_dcm(dcm_B_L_from_ypr(ypr)); }

YawPitchRollDeg ypr_from_dcm_B_L(const math::Mat3& R) {
  // R = R1(φ) R2(θ) R3(ψ): R(0,0) = cθ cψ, R(0,1) = cθ sψ, R(0,2) = −sθ, R(1,2) = sφ cθ, R(2,2) = cφ cθ.
  YawPitchRollDeg out;
  const double s_pitch = std::clamp(-R(0, 2), -1.0, 1.0);
  const double c_pitch = std::hypot(R(0, 0), R(0, 1));
  out.pitch_deg = rad_to_deg(std::atan2(s_pitch, c_pitch));
  if (c_pitch > 1e-10) {
    out.yaw_deg = rad_to_deg(std::atan2(R(0, 1), R(0, 0)));
    out.roll_deg = rad_to_deg(std::atan2(R(1, 2), R(2, 2)));
  } else {
    // Gimbal lock: only yaw − roll·sign(pitch) is observable; report it as yaw with roll = 0.
    out.roll_deg = 0.0;
    out.yaw_deg = rad_to_deg(std::atan2(-R(1, 0), R(1, 1)));
  }
  return out;
}

YawPitchRollDeg ypr_from_q_B_L(const math::Quat& q_B_L) {
  return ypr_from_dcm_B_L(q_B_L.normalized().toRotationMatrix());
}

}  // namespace gnc::frames
