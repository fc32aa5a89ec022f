#pragma once
// LVLH-referenced yaw–pitch–roll, 3-2-1 sequence (docs/design.md §4): R_B_L = R_x(roll) R_y(pitch) R_z(yaw),
// with frame (passive) elementary rotations.
#include "math/rotation.hpp"

namespace gnc::frames {

struct YawPitchRollDeg {
  double yaw_deg = 0.0;
  double pitch_deg = 0.0;
  double roll_deg = 0.0;
};

math::Mat3 dcm_B_L_from_ypr(const YawPitchRollDeg& ypr);
math::Quat q_B_L_from_ypr(const YawPitchRollDeg& ypr);

// Inverse: yaw, roll in (−180°, 180°], pitch in [−90°, 90°]. At pitch = ±90° (gimbal lock) roll is set to 0
// and the whole rotation about the vertical is reported as yaw.
YawPitchRollDeg ypr_from_q_B_L(const math::Quat& q_B_L);
YawPitchRollDeg ypr_from_dcm_B_L(const math::Mat3& R_B_L);

}  // namespace gnc::frames
