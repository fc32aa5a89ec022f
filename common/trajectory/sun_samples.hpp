#pragma once
#include <vector>

#include "thermal/sun_sample.hpp"
#include "trajectory/sample.hpp"

namespace gnc::trajectory {

// The SSV metrics' input from a trajectory: s_B = R_B_I s_I per sample.
std::vector<thermal::SunSample> sun_samples(const Trajectory& trajectory);

}  // namespace gnc::trajectory
