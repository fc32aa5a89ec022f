#include "thermal/sun_sample.hpp"

#include <cmath>
#include <stdexcept>

namespace gnc::thermal {

SunSample make_sun_sample(double t_s, const math::Quat& q_B_I, const math::Vec3& sun_I, bool sunlit) {
  if (!std::isfinite(t_s) || !q_B_I.coeffs().allFinite() || !sun_I.allFinite())
    throw std::invalid_argument("sun sample: time, attitude and sun vector must be finite");
  if (!(sun_I.norm() > 0.0) || !(q_B_I.norm() > 0.0))
    throw std::invalid_argument("sun sample: zero sun vector or zero quaternion");
  return {t_s, (q_B_I.normalized() * sun_I.normalized()).normalized(), sunlit};
}

std::int64_t time_ns(double t_s) { return std::llround(t_s * 1e9); }

double sun_rate_deg_per_min(const SunSample& a, const SunSample& b) {
  return math::rad_to_deg(math::angle_between_rad(a.sun_B, b.sun_B)) / ((b.t_s - a.t_s) / math::kSecondsPerMinute);
}

}  // namespace gnc::thermal
