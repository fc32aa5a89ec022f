#include "trajectory/sun_samples.hpp"

namespace gnc::trajectory {

std::vector<thermal::SunSample> sun_samples(const Trajectory& trajectory) {
  std::vector<thermal::SunSample> out;
  out.reserve(trajectory.size());
  for (const auto& s : trajectory) out.push_back(thermal::make_sun_sample(s.t_s, s.q_B_I, s.sun_I, s.sunlit));
  return out;
}

}  // namespace gnc::trajectory
