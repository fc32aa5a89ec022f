#pragma once
// One row of a trajectory (docs/design.md §12 CSV contract): time, attitude q_B_I, body rate w_B (rad/s), control
// torque on the body (N·m), ECI position/velocity (m, m/s), unit sun vector s_I and the sunlit flag.
#include <vector>

#include "math/rotation.hpp"

namespace gnc::trajectory {

struct TrajectorySample {
  double t_s = 0.0;
  math::Quat q_B_I = math::Quat::Identity();
  math::Vec3 w_B = math::Vec3::Zero();
  math::Vec3 tau_B = math::Vec3::Zero();
  math::Vec3 r_I = math::Vec3::Zero();
  math::Vec3 v_I = math::Vec3::Zero();
  math::Vec3 sun_I = math::Vec3::UnitX();
  bool sunlit = true;
};

using Trajectory = std::vector<TrajectorySample>;

}  // namespace gnc::trajectory
