#pragma once
// The attitude argument grammar of the ground tool and the CLI (docs/design.md §2, §4):
//   +XVV          body axes aligned with LVLH (yaw = pitch = roll = 0)
//   -XVV          yaw 180°
//   ypr:Y,P,R     LVLH yaw, pitch, roll in degrees (3-2-1), each within [-180, 180]
//                 (a pitch beyond 90° is legal: ypr:0,160,0 is the same attitude as ypr:180,20,180)
#include <string>
#include <string_view>

#include "frames/euler.hpp"

namespace gnc::frames {

struct AttitudeTarget {
  std::string text;     // canonical spelling, e.g. "+XVV" or "ypr:10,0,-5"
  YawPitchRollDeg ypr;  // LVLH-referenced
  math::Quat q_B_L() const { return q_B_L_from_ypr(ypr); }
};

// Throws std::invalid_argument with a message naming the offending text and the accepted forms.
AttitudeTarget parse_attitude(std::string_view text);

}  // namespace gnc::frames
