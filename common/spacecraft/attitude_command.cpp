#include "spacecraft/attitude_command.hpp"

#include <cmath>
#include <sstream>

namespace gnc::spacecraft {

namespace {

std::string format(double value) {
  std::ostringstream s;
  s.precision(9);
  s << value;
  return s.str();
}

}  // namespace

std::optional<std::string> command_content_error(const AttitudeCommand& c, const CommandLimits& limits) {
  if (!std::isfinite(c.t_s)) return "command time is not finite";
  if (!c.q_B_I.coeffs().allFinite()) return "q_B_I is not finite";
  const double norm = c.q_B_I.norm();
  if (!math::is_unit_quaternion(c.q_B_I.w(), c.q_B_I.x(), c.q_B_I.y(), c.q_B_I.z(), limits.unit_norm_tolerance))
    return "q_B_I is not a unit quaternion: |q| = " + format(norm) + " (tolerance " +
           format(limits.unit_norm_tolerance) + ")";
  if (!c.w_B.allFinite()) return "w_B is not finite";
  if (c.w_B.norm() > limits.max_rate_rad_per_s)
    return "w_B magnitude " + format(c.w_B.norm()) + " rad/s exceeds the bound " + format(limits.max_rate_rad_per_s) +
           " rad/s";
  if (!c.wdot_B.allFinite()) return "wdot_B is not finite";
  if (c.wdot_B.norm() > limits.max_accel_rad_per_s2)
    return "wdot_B magnitude " + format(c.wdot_B.norm()) + " rad/s^2 exceeds the bound " +
           format(limits.max_accel_rad_per_s2) + " rad/s^2";
  if (!c.tau_ff_B.allFinite()) return "tau_ff_B is not finite";
  return std::nullopt;
}

}  // namespace gnc::spacecraft
