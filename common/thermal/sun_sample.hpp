#pragma once
// One sample of the sun as the body sees it: the input of both SSV metrics (docs/design.md §6).
#include <cstdint>

#include "math/rotation.hpp"

namespace gnc::thermal {

struct SunSample {
  double t_s = 0.0;
  math::Vec3 sun_B = math::Vec3::UnitX();  // unit, body components
  bool sunlit = true;
};

// s_B = R_B_I s_I. Throws std::invalid_argument on non-finite input or a zero sun vector.
SunSample make_sun_sample(double t_s, const math::Quat& q_B_I, const math::Vec3& sun_I, bool sunlit);

// Simulation time in integer nanoseconds: dwell accumulates Δt exactly in these units, so that any two
// evaluation orders (batch, streaming) give bit-identical dwell times.
std::int64_t time_ns(double t_s);

// Angular rate of the sun between two samples, deg/min (docs/design.md §6 item 1).
double sun_rate_deg_per_min(const SunSample& a, const SunSample& b);

}  // namespace gnc::thermal
