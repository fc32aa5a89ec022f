#include "trajectory/ephemeris_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gnc::trajectory {

Trajectory sample_over_ephemeris(const ephem::EphemerisModel& ephemeris, double t0_s, double tf_s, double dt_s,
                                 const AttitudeAt& attitude) {
  if (!std::isfinite(dt_s) || !(dt_s > 0.0)) throw std::invalid_argument("trajectory: sample step must be positive");
  if (!std::isfinite(t0_s) || !std::isfinite(tf_s) || !(tf_s >= t0_s))
    throw std::invalid_argument("trajectory: sample span must be finite with t0 <= tf");
  // The 1e-9 slack keeps a span that is a multiple of dt up to rounding from gaining a zero-length last step.
  const auto steps = static_cast<long long>(std::ceil((tf_s - t0_s) / dt_s - 1e-9));
  Trajectory out;
  out.reserve(static_cast<std::size_t>(steps + 1));
  for (long long k = 0; k <= steps; ++k) {
    const double t = std::min(tf_s, t0_s + static_cast<double>(k) * dt_s);
    const ephem::EphemerisSnapshot e = ephemeris.at(t);
    const AttitudeColumns a = attitude(t, e);
    out.push_back({t, a.q_B_I, a.w_B, a.tau_B, e.orbit.r_I, e.orbit.v_I, e.sun_I, e.sunlit});
  }
  return out;
}

}  // namespace gnc::trajectory
