#include "planning/maneuver_profile.hpp"

#include <cmath>
#include <stdexcept>

namespace gnc::planning {

AccelCoastDecelProfile::AccelCoastDecelProfile(double angle_rad, double duration_s, AccelCoastDecelFractions f)
    : angle_rad_(angle_rad), duration_s_(duration_s) {
  if (!std::isfinite(angle_rad) || angle_rad < 0.0)
    throw std::invalid_argument("maneuver profile: angle must be finite and >= 0");
  if (!std::isfinite(duration_s) || !(duration_s > 0.0))
    throw std::invalid_argument("maneuver profile: duration must be positive");
  const auto in_unit = [](double x) { return std::isfinite(x) && x > 0.0 && x <= 1.0; };
  if (!in_unit(f.accelerate) || !in_unit(f.decelerate) || f.accelerate + f.decelerate > 1.0 + 1e-12)
    throw std::invalid_argument("maneuver profile: accelerate and decelerate fractions must be in (0, 1] with a sum <= 1");
  t_accel_s_ = f.accelerate * duration_s;
  t_decel_s_ = f.decelerate * duration_s;
  // angle = rate · (T − t_a/2 − t_d/2): the trapezoid's area.
  coast_rate_ = angle_rad / (duration_s - 0.5 * t_accel_s_ - 0.5 * t_decel_s_);
}

ProfilePoint AccelCoastDecelProfile::at(double t) const {
  // Right-continuous at the phase boundaries: the value at a boundary is the one that holds just after it,
  // which is what a zero-order-hold controller commanding at that instant must apply.
  ProfilePoint p;
  if (t < 0.0) return p;
  if (t >= duration_s_) {
    p.angle_rad = angle_rad_;
    return p;
  }
  const double t_dec0 = duration_s_ - t_decel_s_;
  if (t < t_accel_s_) {
    const double a = coast_rate_ / t_accel_s_;
    p = {0.5 * a * t * t, a * t, a};
  } else if (t < t_dec0) {
    p = {coast_rate_ * (t - 0.5 * t_accel_s_), coast_rate_, 0.0};
  } else {
    // Written from the end so that the final angle is exact.
    const double a = coast_rate_ / t_decel_s_, left = duration_s_ - t;
    p = {angle_rad_ - 0.5 * a * left * left, a * left, -a};
  }
  return p;
}

}  // namespace gnc::planning
